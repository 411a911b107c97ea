polywear_test(test_host_core LABELS unit SOURCES test_schema.cpp test_overrides.cpp test_json_io.cpp
  test_parameters.cpp)
