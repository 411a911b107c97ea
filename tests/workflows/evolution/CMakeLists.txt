polywear_test(test_evolution LABELS cli SOURCES test_evolution.cpp TIMEOUT 900)
polywear_test(test_experiment_files LABELS long SOURCES test_experiment_files.cpp TIMEOUT 14400)
polywear_test(test_evolution_fd_unit LABELS unit verification SOURCES test_evolution_fd_unit.cpp)
polywear_test(test_evolution_fd_cli LABELS cli SOURCES test_evolution_fd_cli.cpp TIMEOUT 600)
polywear_test(test_evolution_methods LABELS validation heavy SOURCES test_evolution_methods.cpp TIMEOUT 900)
# The revolutions routine's mapping onto the angle grid against the OOR it was given
# (a smooth track, 2.5 revolutions: seconds).
polywear_test(test_revolutions LABELS verification SOURCES test_revolutions.cpp)
