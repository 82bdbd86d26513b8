# Google Benchmark targets (speed work is measured here, never by timed unit tests).
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE repose_engine repose_study benchmark::benchmark
                      repose_warnings)

add_executable(bench_scenarios bench_scenarios.cpp)
target_link_libraries(bench_scenarios PRIVATE repose_engine repose_study benchmark::benchmark
                      repose_warnings)
target_compile_definitions(bench_scenarios PRIVATE REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The LAMMPS comparison's Repose side and input generator (bench/peers/lammps_lift.sh).
add_executable(peer_lift peers/peer_lift.cpp)
target_link_libraries(peer_lift PRIVATE repose_engine repose_study repose_warnings)

# The LAMMPS scaling comparison (bench/peers/lammps_box.sh): settling boxes of N disks.
add_executable(peer_box peers/peer_box.cpp)
target_link_libraries(peer_box PRIVATE repose_engine repose_study repose_warnings)
