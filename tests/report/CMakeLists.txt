packbed_add_test_suite(tests_report packbed::report packbed::resolve)
