file(GLOB FERRO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ferro ${FERRO_CLI_SOURCES})
target_link_libraries(ferro PRIVATE ferro::analyses ferro::calculix CLI11::CLI11 ferro_warnings)
target_compile_definitions(ferro PRIVATE FERRO_VERSION="${PROJECT_VERSION}"
  FERRO_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
