# The determinism test compares whole reports through report/analysis_report (to_json).
packbed_add_test_suite(tests_porosity packbed::porosity packbed::report packbed::resolve OpenMP::OpenMP_CXX)
