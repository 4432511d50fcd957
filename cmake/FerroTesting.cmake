# ferro_add_test(name SOURCES ... DEPS ... LABELS ...)
# One GoogleTest executable per source file; data paths come from compile definitions.
function(ferro_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main ferro_warnings)
  target_compile_definitions(${name} PRIVATE
    FERRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FERRO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    FERRO_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    FERRO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # gtest_discover_tests (CMake 3.25) flattens a property's list into separate arguments, which
  # kept only the first label; the labels are joined into one ("unit_validation"), which
  # `ctest -L unit` and `ctest -L validation` (regular expressions) both select.
  string(REPLACE ";" "_" _labels "${ARG_LABELS}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${_labels}" DISCOVERY_TIMEOUT 60)
endfunction()
