# Closed forms and limits of the shared contact mechanics (verification) and Kalker's
# published FASTSIM examples (validation; provenance in README.md).
polywear_test(test_mechanics LABELS verification SOURCES test_hertz.cpp test_kalker.cpp test_fastsim.cpp)
polywear_test(test_fastsim_kalker1982 LABELS validation SOURCES test_fastsim_kalker1982.cpp)
# The FASTSIM implementation against the same algorithm written out plainly (regression).
polywear_test(test_fastsim_reference LABELS unit SOURCES test_fastsim_reference.cpp)
