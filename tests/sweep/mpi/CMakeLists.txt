# softpack under mpirun: each .prm is handed to mpi_sweep_driver, which starts mpirun itself
# (2 or 3 ranks, --oversubscribe for machines with fewer cores); the test's name says what it
# checks (see the driver's first lines).
add_executable(mpi_sweep_driver mpi_sweep_driver.cc)
target_compile_definitions(mpi_sweep_driver PRIVATE SOFTPACK_BINARY="$<TARGET_FILE:softpack>"
                                                    MPIEXEC="${DEAL_II_MPIEXEC}")
add_dependencies(mpi_sweep_driver softpack)
# Relinked (and so the tests rerun) whenever softpack's code changes.
target_link_libraries(mpi_sweep_driver softpack_lib)
set(TEST_TARGET mpi_sweep_driver)
deal_ii_pickup_tests()
