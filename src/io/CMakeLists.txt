file(GLOB FERRO_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Ferro's model files: each spec's schema declared once (ferro::schema) and read into the engines'
# specs. The engines stay PUBLIC: io's public headers include each of them.
#   track:     track_model_file.h, irregularity_file.h
#   multibody: mbs_model_file.h
#   contact:   contact_case_file.h (contact/wheel_rail_contact.h)
#   cosim:     run_file.h (cosim/cosimulation.h)
ferro_add_module(io SOURCES ${FERRO_IO_SOURCES}
  PUBLIC_DEPS ferro::schema ferro::fem ferro::track ferro::multibody ferro::contact ferro::cosim
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
