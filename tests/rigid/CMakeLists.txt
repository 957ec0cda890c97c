packbed_add_test_suite(tests_rigid packbed::rigid packbed::core packbed::resolve OpenMP::OpenMP_CXX)
