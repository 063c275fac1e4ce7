# Loop throughput benchmark: per-loop interactions per second on a 64^3
# lattice. Run through bench/trade/trade.py --throughput, or by hand:
#   build/bench/throughput/bench_loops [--side 64] [--config classic:cubic:48]
add_executable(bench_loops bench_loops.cpp)
target_link_libraries(bench_loops PRIVATE sphs_engine_instances)
