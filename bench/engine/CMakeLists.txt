# Engine benchmark: 64^3 periodic uniform box, classic/cubic/48 and
# SPHS/HOCT4/442. Run: build/bench/engine/bench_engine [--side 64] [--steps 3]
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE sphs_engine_instances)
# Neighbour loops alone (space + gather_ranges, no task graph), thread CPU time
# per loop and an in-process A/B against the naive traversal:
# build/bench/engine/bench_gather_ab [--side 48] [--only classic|sphs] [--naive]
add_executable(bench_gather_ab bench_gather_ab.cpp)
target_link_libraries(bench_gather_ab PRIVATE sphs_space sphs_physics sphs_options)
# One Space::rebuild of a jittered lattice: top grid and 1 vs 2 threads A/B:
# build/bench/engine/bench_rebuild [--side 100] [--reps 3] [--jitter 0.2]
add_executable(bench_rebuild bench_rebuild.cpp)
target_link_libraries(bench_rebuild PRIVATE sphs_space sphs_physics TBB::tbb)
