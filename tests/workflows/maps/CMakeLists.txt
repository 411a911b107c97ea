# The speed map, the modes and the per-kind tendency through the command line, cut short
# (the full experiment files run in test_analyses_long).
polywear_test(test_maps_cli LABELS cli SOURCES test_maps_cli.cpp TIMEOUT 900)
