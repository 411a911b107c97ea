cmake_minimum_required(VERSION 3.20)
project(polywear VERSION 0.1.0 DESCRIPTION "Railway wheel polygonization by wear simulation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYWEAR_BUILD_TESTS "Build the test suite" ON)
option(POLYWEAR_BUILD_BENCH "Build the benchmark programs" ON)
option(POLYWEAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POLYWEAR_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
option(POLYWEAR_WITH_MPI "Use MPI for sweeps when it is found" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PolywearWarnings)

if(POLYWEAR_FUZZ)
  # Fuzzing needs clang's libFuzzer, and is only worth it with the sanitizers: every
  # target gets coverage instrumentation, the harnesses in tests/fuzz link libFuzzer.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POLYWEAR_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(POLYWEAR_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(POLYWEAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Simbody REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB QUIET)
if(POLYWEAR_WITH_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
endif()

# Everything a run produces lands under bin/ so that the plug-ins sit in the
# `plugins` folder beside the executable, exactly as after installation.
set(POLYWEAR_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
set(POLYWEAR_PLUGIN_OUTPUT_DIR ${POLYWEAR_BIN_DIR}/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${POLYWEAR_BIN_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(POLYWEAR_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/polywear/plugins)
set(POLYWEAR_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/polywear)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")

include(PolywearPlugin)

add_subdirectory(host)
add_subdirectory(plugins)

# What `polywear run` needs and nothing more: the program and every in-tree plug-in,
# without the tests and benchmarks (`./setup.sh run` builds this target only).
get_property(polywear_plugin_targets GLOBAL PROPERTY POLYWEAR_PLUGIN_TARGETS)
add_custom_target(polywear_program)
add_dependencies(polywear_program polywear ${polywear_plugin_targets})

if(POLYWEAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POLYWEAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(DIRECTORY models/ DESTINATION ${POLYWEAR_INSTALL_DATA_DIR}/models)
