# Bad input: each .prm is handed to softpack by expect_failure, which prints what softpack
# printed, its exit status and whether the output directory that existed was left alone.
add_executable(expect_failure expect_failure.cc)
target_compile_definitions(expect_failure PRIVATE SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
add_dependencies(expect_failure softpack)
# The test outputs are regenerated when their target changes: linking the library (unused)
# relinks expect_failure, and so reruns these tests, whenever softpack's code changes.
target_link_libraries(expect_failure softpack_lib)
set(TEST_TARGET expect_failure)
deal_ii_pickup_tests()
