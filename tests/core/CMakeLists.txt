packbed_add_test_suite(tests_core packbed::core packbed::geometry packbed::resolve packbed::dem)
