set(TEST_TARGET softpack)
set(TEST_LIBRARIES softpack_lib)
deal_ii_pickup_tests()
