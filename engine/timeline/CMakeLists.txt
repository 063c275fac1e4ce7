# engine/timeline: the integer time line and its mapping to time (time_line.hpp).
add_library(sphs_timeline STATIC time_line.cpp)
target_link_libraries(sphs_timeline PUBLIC sphs_engine_core)
