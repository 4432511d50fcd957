# The declared schema of a configuration file (Drake's name-value archives, deal.II's
# declare_entry): each key once, with type, unit, range, default and meaning; from that one
# declaration the YAML reader with file:line:col errors, the --set overrides, the resolved echo and
# the Markdown key reference. Also CSV tables, which the schemas read as table-valued keys.
file(GLOB FERRO_SCHEMA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ferro_add_module(schema SOURCES ${FERRO_SCHEMA_SOURCES}
  PUBLIC_DEPS ferro::common
  PRIVATE_DEPS yaml-cpp)
