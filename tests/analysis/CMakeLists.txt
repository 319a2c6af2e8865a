set(TEST_TARGET softpack)
set(TEST_LIBRARIES softpack_lib)
# The bad-input checks run the executable itself, to see its exit status.
add_compile_definitions(SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
deal_ii_pickup_tests()
