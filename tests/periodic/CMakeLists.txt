# Periodic cells (Domain/Boundary = periodic): unit tests linked to the library, and runs of the
# executable (SOFTPACK_BINARY) whose snapshots are analysed.
set(TEST_TARGET softpack)
set(TEST_LIBRARIES softpack_lib)
add_compile_definitions(SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
deal_ii_pickup_tests()
