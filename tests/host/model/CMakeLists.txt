add_library(model_fixture_contact MODULE fixture_hertz_linear.cpp)
target_link_libraries(model_fixture_contact PRIVATE polywear::plugin_api polywear::mechanics)
set_target_properties(model_fixture_contact PROPERTIES PREFIX "" OUTPUT_NAME "fixture_hertz_linear"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins CXX_VISIBILITY_PRESET hidden)

polywear_test(test_model LABELS verification SOURCES test_wheelset_system.cpp TIMEOUT 900
  DEPENDS model_fixture_contact)
target_compile_definitions(test_model PRIVATE MODEL_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")

# Textbook cases of the wheel–rail kinematics (constant skew and slope, OOR curvature,
# Klingel, linear critical speed): simulations of seconds each, hence `heavy`.
polywear_test(test_kinematics LABELS verification heavy SOURCES test_kinematics.cpp TIMEOUT 900)
add_dependencies(test_kinematics model_fixture_contact)
target_compile_definitions(test_kinematics PRIVATE MODEL_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")

# The declarations of the model file, the integrator and the shared experiment sections
# against what reaches the structs (the contact table of the reference profiles: ~1 s).
polywear_test(test_model_configuration LABELS unit SOURCES test_model_configuration.cpp)

# The modes of the running system against the two-mass system and a hand-calculated
# bounce on the primary suspension (linearisations only: seconds).
polywear_test(test_running_modes LABELS verification SOURCES test_running_modes.cpp)
add_dependencies(test_running_modes model_fixture_contact)
target_compile_definitions(test_running_modes PRIVATE MODEL_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")

# The closed-form equations of motion and their stepping against Simbody's realisation and
# RungeKuttaMersonIntegrator (a quarter of a second of simulation).
polywear_test(test_closed_form_dynamics LABELS verification SOURCES test_closed_form_dynamics.cpp
  DEPENDS model_fixture_contact)
target_compile_definitions(test_closed_form_dynamics PRIVATE MODEL_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")
