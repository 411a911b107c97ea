# compare_contact: the creep-curve arithmetic against closed forms, with the contact
# plug-ins loaded as the program loads them, and the experiment type through the command
# line, with a contact plug-in of a user's own loaded from a plug-in path.
add_library(compare_contact_fixture MODULE fixture_tanh_creep.cpp)
target_link_libraries(compare_contact_fixture PRIVATE polywear::plugin_api polywear::mechanics)
set_target_properties(compare_contact_fixture PROPERTIES PREFIX "" OUTPUT_NAME "fixture_tanh_creep"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins CXX_VISIBILITY_PRESET hidden)
set(contact_plugins polywear_plugin_hertz_fastsim polywear_plugin_hertz_linear
                    polywear_plugin_hertz_polach polywear_plugin_hertz_she)

polywear_test(test_creep_curves LABELS verification SOURCES test_creep_curves.cpp
              DEPENDS ${contact_plugins} compare_contact_fixture)
target_compile_definitions(test_creep_curves PRIVATE
  FIXTURE_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")

# Short runs of the experiment (FRF, evolution per model): seconds of physics each.
polywear_test(test_compare_contact LABELS cli heavy SOURCES test_compare_contact.cpp
              ../../support/report_dom.cpp TIMEOUT 900
              DEPENDS ${contact_plugins} compare_contact_fixture)
target_compile_definitions(test_compare_contact PRIVATE
  FIXTURE_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")
