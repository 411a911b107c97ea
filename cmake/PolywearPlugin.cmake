# polywear_add_plugin(<name> SOURCES ... [LINK_MECHANICS])
#
# Builds one plug-in library named polywear_<name>.so into the `plugins` folder
# beside the executable (build tree) and installs it next to the installed one.
# Used by the in-tree plug-ins; out-of-tree plug-ins use the same function from the
# installed polywear CMake package.
function(polywear_add_plugin name)
  cmake_parse_arguments(PW "LINK_MECHANICS" "" "SOURCES" ${ARGN})
  set(target polywear_plugin_${name})
  add_library(${target} MODULE ${PW_SOURCES})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME "polywear_${name}" PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${POLYWEAR_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    INSTALL_RPATH "$ORIGIN/../..;$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
  target_link_libraries(${target} PRIVATE polywear::plugin_api)
  if(PW_LINK_MECHANICS)
    target_link_libraries(${target} PRIVATE polywear::mechanics)
  endif()
  if(COMMAND polywear_warnings)
    polywear_warnings(${target})
  endif()
  if(DEFINED POLYWEAR_INSTALL_PLUGIN_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${POLYWEAR_INSTALL_PLUGIN_DIR})
  endif()
  # Collected for the in-tree target `polywear_program` (the program and its plug-ins).
  set_property(GLOBAL APPEND PROPERTY POLYWEAR_PLUGIN_TARGETS ${target})
endfunction()
