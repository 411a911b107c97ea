polywear_test(test_cli LABELS cli SOURCES test_cli.cpp)
polywear_test(test_cli_model LABELS cli SOURCES test_cli_model.cpp DEPENDS model_fixture_contact)
polywear_test(test_cli_contact_profiles LABELS cli SOURCES test_cli_contact_profiles.cpp)
polywear_test(test_report LABELS cli SOURCES test_report.cpp ../support/report_dom.cpp TIMEOUT 900)
polywear_test(test_report_types LABELS cli heavy SOURCES test_report_types.cpp ../support/report_dom.cpp
  TIMEOUT 900)
