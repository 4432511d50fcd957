# The Python module `ferro`: the compiled part `ferro._core` (pybind11, over ferro::analyses and so the
# same libraries as the CLI) beside the pure-Python package python/ferro/. The extension is built
# into python/ferro/ of the build tree, so that PYTHONPATH=build/python imports the package
# there; scripts/setup.sh installs both for /usr/bin/python3.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for (Debian's, which has numpy)")
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(ferro_python_core MODULE core_module.cpp)
set_target_properties(ferro_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ferro)
target_link_libraries(ferro_python_core PRIVATE ferro::analyses ferro_warnings)
# The track program of a mapped run is the `ferro` CLI built beside the module.
target_compile_definitions(ferro_python_core PRIVATE
  FERRO_CLI_PATH="$<TARGET_FILE:ferro>" FERRO_VERSION="${PROJECT_VERSION}")

# The pure-Python package, copied next to the extension at every build.
file(GLOB FERRO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ferro/*.py)
add_custom_target(ferro_python ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${FERRO_PYTHON_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/ferro/
  DEPENDS ${FERRO_PYTHON_SOURCES} ferro_python_core ferro
  COMMENT "Python package ferro in ${CMAKE_CURRENT_BINARY_DIR}")

# Installed for /usr/bin/python3 by scripts/setup.sh (cmake --install build --component python):
# into its site-packages for local installs (Debian: /usr/local/lib/python3.X/dist-packages).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE _ferro_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FERRO_PYTHON_INSTALL_DIR "${_ferro_site}" CACHE PATH "Where `cmake --install --component python` puts the package ferro")
install(TARGETS ferro_python_core LIBRARY DESTINATION ${FERRO_PYTHON_INSTALL_DIR}/ferro COMPONENT python)
install(FILES ${FERRO_PYTHON_SOURCES} DESTINATION ${FERRO_PYTHON_INSTALL_DIR}/ferro COMPONENT python)

# The pytest files, one CTest test each (so that ctest -j runs them side by side), on the
# package of this build tree.
if(FERRO_BUILD_TESTS)
  file(GLOB FERRO_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_test ${FERRO_PYTHON_TESTS})
    get_filename_component(_name ${_test} NAME_WE)
    add_test(NAME python_${_name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_test}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${_name} PROPERTIES
      LABELS regression
      TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FERRO_SOURCE_DIR=${PROJECT_SOURCE_DIR};FERRO_EXECUTABLE=$<TARGET_FILE:ferro>")
  endforeach()
endif()
