set(TEST_LIBRARIES softpack_lib)
deal_ii_pickup_tests()
