# The DEM engine: particles, contact law, walls, neighbour search, integration. Reads no files.
add_library(repose_engine
  definitions.cpp
  laws/hertz_mindlin.cpp
  laws/linear_rolling_vdw.cpp
  neighbor_list.cpp
  particles.cpp
  thread_team.cpp
  time_step.cpp
  world.cpp
  world_state.cpp)
target_include_directories(repose_engine PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(repose_engine PUBLIC Eigen3::Eigen Threads::Threads PRIVATE repose_warnings)
