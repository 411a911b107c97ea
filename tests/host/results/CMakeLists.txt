polywear_test(test_host_report LABELS unit SOURCES test_report.cpp ../../support/report_dom.cpp)
polywear_test(test_csv LABELS unit SOURCES test_csv.cpp)
