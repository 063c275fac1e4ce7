# Scheduler overhead per task (empty bodies). Google Benchmark (libbenchmark-dev).
add_executable(bench_scheduler bench_scheduler.cpp)
target_link_libraries(bench_scheduler PRIVATE sphs_tasks benchmark::benchmark)
