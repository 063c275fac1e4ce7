# engine/units: internal unit system and physical constants.
add_library(sphs_units STATIC unit_system.cpp physical_constants.cpp)
target_link_libraries(sphs_units PUBLIC sphs_engine_core)
