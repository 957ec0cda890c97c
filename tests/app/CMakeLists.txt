# The app's units (compare, sweep, calibrate, pack_run) are tested in-process through packbed_cli;
# the end-to-end tests run the real binary.
packbed_add_test_suite(tests_app packbed_cli OpenMP::OpenMP_CXX)
