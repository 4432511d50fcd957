# Post-processing as vehicle engineers do it: EN 12299 ride comfort, Sperling's Wz,
# EN 14363 filters, sliding means and limits. Depends on common only (Eigen), so that cosim, io,
# the CLI and the Python module can all use it.
file(GLOB FERRO_ASSESSMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ferro_add_module(assessment SOURCES ${FERRO_ASSESSMENT_SOURCES} PUBLIC_DEPS ferro::common ferro::math
                 PRIVATE_DEPS nlohmann_json::nlohmann_json)
