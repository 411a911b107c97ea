polywear_test(test_host_report LABELS unit SOURCES test_report.cpp ../../support/report_dom.cpp)
