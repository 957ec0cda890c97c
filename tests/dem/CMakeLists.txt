packbed_add_test_suite(tests_dem packbed::dem packbed::drop OpenMP::OpenMP_CXX)
