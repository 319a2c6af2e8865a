# Damaged inputs (prm, CSV, HDF5 snapshots and checkpoints) handed to softpack: each must end in
# exit 0 or in exit 2 with one clear line (inputs.cc). Runs the executable for the resume path.
set(TEST_LIBRARIES softpack_lib)
add_compile_definitions(SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
deal_ii_pickup_tests()
