file(GLOB FERRO_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The engines stay PUBLIC: io's public headers include each of them.
#   track:     track_model_file.h, static_results.h, dynamic_results.h, irregularity_file.h
#   multibody: mbs_model_file.h, mbs_results.h
#   contact:   contact_case_file.h (contact/wheel_rail_contact.h)
#   cosim:     run_file.h, run_results.h (cosim/cosimulation.h)
#   fem:       calculix_deck.h, calculix_dynamic_deck.h (fem/mesh.h)
# math is used by the sources only (run_results.cpp, mbs_results.cpp).
ferro_add_module(io SOURCES ${FERRO_IO_SOURCES}
  PUBLIC_DEPS ferro::fem ferro::track ferro::multibody ferro::contact ferro::cosim
  PRIVATE_DEPS ferro::math yaml-cpp nlohmann_json::nlohmann_json)
# plot_scripts.cpp finds scripts/ of this source tree (unless FERRO_SCRIPTS_DIR says otherwise).
set_source_files_properties(plot_scripts.cpp PROPERTIES COMPILE_DEFINITIONS FERRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
