# Google Benchmark targets (speed work is measured here, never by timed unit tests).
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE repose_engine repose_study benchmark::benchmark
                      repose_warnings)
