packbed_add_test_suite(tests_app packbed::core)
