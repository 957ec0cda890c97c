packbed_add_test_suite(tests_porosity packbed::porosity OpenMP::OpenMP_CXX)
