# Checkpoint and restart: each .prm is handed to kill_and_resume, which runs it uninterrupted,
# kills a second run with SIGKILL after its first checkpoint, checks that a foreign or damaged
# checkpoint is refused, resumes, and compares the two runs' outputs.
add_executable(kill_and_resume kill_and_resume.cc)
target_compile_definitions(kill_and_resume PRIVATE SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
add_dependencies(kill_and_resume softpack)
# Linked to the library (unused) so that the tests rerun whenever softpack's code changes.
target_link_libraries(kill_and_resume softpack_lib)
set(TEST_TARGET kill_and_resume)
# The .cc tests here (checkpoint_checksum) are programs of their own, linked to the library.
set(TEST_LIBRARIES softpack_lib)
deal_ii_pickup_tests()
