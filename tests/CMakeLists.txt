# One test executable per *_test.cpp, labelled by its folder's LABELS (tests/<module>/).
function(ferro_add_test_dir dir deps labels)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(_src ${_tests})
    get_filename_component(_name ${_src} NAME_WE)
    set(_labels ${labels})
    # Tests against analytical solutions carry the validation label wherever they live.
    if(_name MATCHES "on_foundation|mbs_simulator|contact_geometry|hertz|creep|wheel_rail_contact|en15302|kik_piotrowski|worn_profile")
      list(APPEND _labels validation)
      list(REMOVE_DUPLICATES _labels)
    endif()
    ferro_add_test(${dir}_${_name} SOURCES ${_src} DEPS ${deps} LABELS "${_labels}")
    # Tests that run the `ferro` program need it built first.
    if(_name MATCHES "cli")
      add_dependencies(${dir}_${_name} ferro)
    endif()
  endforeach()
endfunction()

ferro_add_test_dir(common "ferro::common" unit)
ferro_add_test_dir(math "ferro::math" unit)
ferro_add_test_dir(fem "ferro::fem" unit)
ferro_add_test_dir(track "ferro::track" "unit;validation")
ferro_add_test_dir(multibody "ferro::multibody" unit)
ferro_add_test_dir(contact "ferro::contact" unit)
ferro_add_test_dir(cosim "ferro::cosim" "unit;validation")
ferro_add_test_dir(schema "ferro::schema" unit)
ferro_add_test_dir(io "ferro::io" unit)
ferro_add_test_dir(results "ferro::results" unit)
ferro_add_test_dir(assessment "ferro::assessment" "unit;validation")
ferro_add_test_dir(validation "ferro::analyses;ferro::calculix" validation)
ferro_add_test_dir(cli "ferro::analyses" regression)


# Every C++ source laid out as .clang-format says (scripts/setup.sh installs clang-format).
add_test(NAME SourceLayout.EveryCppFileIsClangFormatted COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(SourceLayout.EveryCppFileIsClangFormatted PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
