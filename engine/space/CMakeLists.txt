# engine/space: cells, the tree, interaction lists, the rebuild criterion.
add_library(sphs_space STATIC space.cpp space_state.cpp)
target_link_libraries(sphs_space PUBLIC sphs_engine_core PRIVATE TBB::tbb)
