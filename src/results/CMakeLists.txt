# The result files of every analysis, written as the run goes: CSV tables, JSON summaries, VTK
# series for ParaView, the assessment tables, the HTML report, and the Python plotting scripts
# run on them (docs/cosim.md, docs/assessment.md).
file(GLOB FERRO_RESULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ferro_add_module(results SOURCES ${FERRO_RESULTS_SOURCES}
  PUBLIC_DEPS ferro::io ferro::assessment nlohmann_json::nlohmann_json  # assessment_results.h
  PRIVATE_DEPS ferro::math)
# plot_scripts.cpp finds scripts/ of this source tree (unless FERRO_SCRIPTS_DIR says otherwise).
set_source_files_properties(plot_scripts.cpp PROPERTIES COMPILE_DEFINITIONS FERRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
