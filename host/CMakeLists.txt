# The SDK (plug-in API headers), the shared contact mechanics library that plug-ins
# may link, the core library of the program, and the `polywear` executable.

configure_file(include/polywear/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/polywear/version.h @ONLY)

# --- the plug-in API: headers only -------------------------------------------------
add_library(polywear_plugin_api INTERFACE)
add_library(polywear::plugin_api ALIAS polywear_plugin_api)
target_include_directories(polywear_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(polywear_plugin_api INTERFACE BOOST_DLL_USE_STD_FS)
target_link_libraries(polywear_plugin_api INTERFACE nlohmann_json::nlohmann_json)
target_compile_features(polywear_plugin_api INTERFACE cxx_std_17)
set_target_properties(polywear_plugin_api PROPERTIES EXPORT_NAME plugin_api)

# --- shared contact mechanics (Hertz, Kalker, FASTSIM) ----------------------------
file(GLOB POLYWEAR_MECHANICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mechanics/*.cpp)
add_library(polywear_mechanics SHARED ${POLYWEAR_MECHANICS_SOURCES})
add_library(polywear::mechanics ALIAS polywear_mechanics)
target_link_libraries(polywear_mechanics PUBLIC polywear_plugin_api)
set_target_properties(polywear_mechanics PROPERTIES EXPORT_NAME mechanics
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
polywear_warnings(polywear_mechanics)
# FASTSIM's strip march is vectorised over the strips: its loop selects between values
# computed everywhere, which the compiler does only when a comparison or a square root
# may not trap or set errno. No caller reads errno or the floating-point traps; the
# values computed are the IEEE ones either way. No contraction into fused multiply-adds
# (which AVX-512 brings along): every variant of the march rounds alike.
set_source_files_properties(mechanics/fastsim.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")

# --- the built-in default experiment, embedded into the program --------------------
set(POLYWEAR_DEFAULT_EXPERIMENT ${PROJECT_SOURCE_DIR}/models/experiments/default_evolution.json)
set(POLYWEAR_EMBED_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/default_experiment.h)
add_custom_command(OUTPUT ${POLYWEAR_EMBED_HEADER}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${POLYWEAR_DEFAULT_EXPERIMENT} -DOUTPUT=${POLYWEAR_EMBED_HEADER}
          -DSYMBOL=kDefaultExperimentJson -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${POLYWEAR_DEFAULT_EXPERIMENT} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the default experiment")

# --- the results report's page: its script, styles and chart library, embedded so that
# an installed polywear writes self-contained pages (results/report.h) ------------------
set(POLYWEAR_REPORT_HEADERS)
foreach(asset
    "third_party/echarts/echarts.min.js|report_echarts.h|kReportEchartsJs"
    "src/results/report_assets/report.js|report_js.h|kReportJs"
    "src/results/report_assets/report.css|report_css.h|kReportCss")
  string(REPLACE "|" ";" parts "${asset}")
  list(GET parts 0 input)
  list(GET parts 1 header)
  list(GET parts 2 symbol)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/${header}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${input}
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/${header} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${input} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding ${input}")
  list(APPEND POLYWEAR_REPORT_HEADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/${header})
endforeach()

# --- core library: everything of the program but main() ----------------------------
file(GLOB_RECURSE POLYWEAR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER POLYWEAR_CORE_SOURCES EXCLUDE REGEX ".*/src/cli/main\\.cpp$")
add_library(polywear_core STATIC ${POLYWEAR_CORE_SOURCES} ${POLYWEAR_EMBED_HEADER}
  ${POLYWEAR_REPORT_HEADERS})
target_include_directories(polywear_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
                                         PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(polywear_core PUBLIC polywear_plugin_api polywear_mechanics
  SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen CLI11::CLI11 Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(polywear_core PUBLIC
  POLYWEAR_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  POLYWEAR_INSTALL_PLUGIN_SUBDIR="${POLYWEAR_INSTALL_PLUGIN_DIR}"
  POLYWEAR_INSTALL_DATA_SUBDIR="${POLYWEAR_INSTALL_DATA_DIR}")
if(TBB_FOUND)
  target_link_libraries(polywear_core PUBLIC TBB::tbb)
  target_compile_definitions(polywear_core PUBLIC POLYWEAR_HAVE_TBB=1)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(polywear_core PUBLIC MPI::MPI_CXX)
  target_compile_definitions(polywear_core PUBLIC POLYWEAR_HAVE_MPI=1)
endif()
polywear_warnings(polywear_core)

add_executable(polywear src/cli/main.cpp)
target_link_libraries(polywear PRIVATE polywear_core)
polywear_warnings(polywear)

# --- installation: program, SDK and its CMake package -------------------------------
install(TARGETS polywear RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS polywear_plugin_api polywear_mechanics EXPORT polywearTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/polywear DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/polywear/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/polywear)

include(CMakePackageConfigHelpers)
set(POLYWEAR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/polywear)
install(EXPORT polywearTargets NAMESPACE polywear:: DESTINATION ${POLYWEAR_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/polywearConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/polywearConfig.cmake INSTALL_DESTINATION ${POLYWEAR_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/polywearConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/polywearConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/polywearConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/PolywearPlugin.cmake
        DESTINATION ${POLYWEAR_CMAKE_DIR})
