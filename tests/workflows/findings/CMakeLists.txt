# The findings polywear reproduces, guarded (label validation; seconds of simulation
# each, hence heavy).
polywear_test(test_findings LABELS validation heavy SOURCES test_findings.cpp TIMEOUT 900)
