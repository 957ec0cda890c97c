packbed_add_test_suite(tests_drop packbed::drop packbed::resolve)
