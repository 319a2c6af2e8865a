# The biaxial test between four walls (Compression/Loading protocol = biaxial compression): the
# side walls' integrating servo alone, linked to the library, and runs of the executable
# (SOFTPACK_BINARY) whose biaxial.csv, summary.json and snapshots are checked.
set(TEST_TARGET softpack)
set(TEST_LIBRARIES softpack_lib)
add_compile_definitions(SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
deal_ii_pickup_tests()
