packbed_add_test_suite(tests_geometry packbed::geometry packbed::resolve)
