packbed_add_test_suite(tests_dem packbed::dem packbed::drop packbed::resolve OpenMP::OpenMP_CXX)
