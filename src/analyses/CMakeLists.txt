# The analyses as library calls (read the model file, build the model, run it, write its results),
# shared by the command-line program and the Python module so that both give the same files.
file(GLOB FERRO_ANALYSES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ferro_add_module(analyses SOURCES ${FERRO_ANALYSES_SOURCES}
  PUBLIC_DEPS ferro::io ferro::results
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
