# CalculiX, the independent FE reference: input decks written from Ferro's meshes, ccx run as a
# child process, its results read back (docs/calculix.md).
file(GLOB FERRO_CALCULIX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ferro_add_module(calculix SOURCES ${FERRO_CALCULIX_SOURCES}
  PUBLIC_DEPS ferro::fem ferro::cosim)
