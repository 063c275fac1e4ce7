# engine/params: typed parameter schema and YAML parsing.
add_library(sphs_params STATIC
  schema.cpp
  schema_registry.cpp
  schema_gravity.cpp
  schema_cosmology.cpp
  schema_cooling.cpp
  schema_potentials.cpp
  schema_decomposition.cpp
  checks.cpp
  parameters.cpp
  value_parse.cpp
  value_text.cpp
  suggest.cpp
  swift_keys.cpp
  schema_docs.cpp
  schema_defaults.cpp)
target_link_libraries(sphs_params PUBLIC sphs_engine_core PRIVATE yaml-cpp)
