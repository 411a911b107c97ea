# Test tiers are CTest labels: unit (fast, deterministic), verification (closed forms,
# limits, invariants), validation (published data), abi (plug-in loader), cli (the
# command line contract), long (minutes; run with `ctest -L long`, left out of CI).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(polywear_test_support STATIC support/test_support.cpp)
target_include_directories(polywear_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polywear_test_support PUBLIC polywear_core GTest::gtest)
target_compile_definitions(polywear_test_support PUBLIC
  POLYWEAR_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  POLYWEAR_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  POLYWEAR_PROJECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POLYWEAR_PROJECT_BINARY_DIR="${PROJECT_BINARY_DIR}"
  POLYWEAR_EXECUTABLE="$<TARGET_FILE:polywear>")
add_dependencies(polywear_test_support polywear)

# polywear_test(<name> LABELS <label>... SOURCES <file>... [TIMEOUT s] [DEPENDS target...])
function(polywear_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS;SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE polywear_test_support GTest::gtest_main)
  polywear_warnings(${name})
  if(T_DEPENDS)
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
    TEST_LIST ${name}_TESTS PROPERTIES TIMEOUT ${T_TIMEOUT})
  # The labels are set once the tests are discovered (a list of labels does not survive
  # the discovery script's own PROPERTIES): a file CTest includes after the discovered list.
  set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${label_file}
    "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
endfunction()

# Every folder below tests/ with a CMakeLists.txt adds its own tests.
file(GLOB_RECURSE test_lists LIST_DIRECTORIES false ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT test_lists)
foreach(list_file ${test_lists})
  get_filename_component(dir ${list_file} DIRECTORY)
  # Out-of-tree projects used as test inputs have their own top-level CMakeLists.
  if(NOT EXISTS ${dir}/.standalone)
    add_subdirectory(${dir})
  endif()
endforeach()
