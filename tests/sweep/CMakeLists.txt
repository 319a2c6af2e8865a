# softpack sweep: each .prm is handed to sweep_driver, which runs `softpack sweep` on it, again
# (nothing to redo), and once more after one run's record is removed (only that one is redone),
# and prints the table's rows without wall-clock columns.
add_executable(sweep_driver sweep_driver.cc)
target_compile_definitions(sweep_driver PRIVATE SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
add_dependencies(sweep_driver softpack)
# Relinked (and so the tests rerun) whenever softpack's code changes.
target_link_libraries(sweep_driver softpack_lib)
set(TEST_TARGET sweep_driver)
deal_ii_pickup_tests()

# The same under mpirun (tests/sweep/mpi: an area of its own, run by its own driver).
add_subdirectory(mpi)
