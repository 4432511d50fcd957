# libFuzzer targets, one per reader (FERRO_FUZZ=ON, clang only; scripts/fuzz runs them).
# The libraries are built with -fsanitize=fuzzer-no-link (coverage) by the top-level file; each
# target here links libFuzzer's main.
set(FERRO_FUZZERS track_model mbs_model contact_case run_file profile irregularity override)
foreach(_name ${FERRO_FUZZERS})
  add_executable(${_name}_fuzzer ${_name}_fuzzer.cpp)
  target_include_directories(${_name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${_name}_fuzzer PRIVATE ferro::io ferro_warnings)
  target_compile_definitions(${_name}_fuzzer PRIVATE FERRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${_name}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(ferro_fuzzers)
foreach(_name ${FERRO_FUZZERS})
  add_dependencies(ferro_fuzzers ${_name}_fuzzer)
endforeach()
