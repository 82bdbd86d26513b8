# The DEM engine: particles, contact law, walls, neighbour search, integration. Reads no files.
add_library(repose_engine
  definitions.cpp
  laws/hertz_mindlin.cpp
  laws/linear_rolling_vdw.cpp
  neighbor_list.cpp
  particles.cpp
  thread_team.cpp
  time_step.cpp
  vector_path.cpp
  world.cpp
  world_state.cpp)
target_include_directories(repose_engine PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(repose_engine PUBLIC Eigen3::Eigen Threads::Threads PRIVATE repose_warnings)
# No fused multiply-add anywhere in the engine: it rounds once where a * b + c rounds twice, so
# the vector paths below (and -DREPOSE_NATIVE=ON builds) give the bits of the portable build.
# PUBLIC: the engine's inline code (the laws' headers) is compiled into its users too.
target_compile_options(repose_engine PUBLIC -ffp-contract=off)

# The contact law over many pairs at once (engine/laws/linear_lanes.hpp): one loop compiled for
# each x86-64 instruction set, chosen at run time (engine/vector_path.hpp), with sqrt as the
# instruction (-fno-math-errno: correctly rounded, errno never set) and no contraction (said again
# here, where -mfma makes it possible), so that every path rounds as the scalar code does. On other processors only the scalar path.
set(repose_lanes_flags -fno-math-errno -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  # The particles' own work (kick, drift, finish) over many disks at once likewise
  # (engine/particle_lanes.hpp).
  target_sources(repose_engine PRIVATE laws/linear_lanes_sse2.cpp laws/linear_lanes_avx2.cpp
                                       laws/linear_lanes_avx512.cpp particle_lanes_sse2.cpp
                                       particle_lanes_avx2.cpp particle_lanes_avx512.cpp)
  set_source_files_properties(laws/linear_lanes_sse2.cpp particle_lanes_sse2.cpp PROPERTIES
                              COMPILE_OPTIONS "${repose_lanes_flags}")
  set_source_files_properties(laws/linear_lanes_avx2.cpp particle_lanes_avx2.cpp PROPERTIES
                              COMPILE_OPTIONS "${repose_lanes_flags};-mavx2;-mfma")
  set_source_files_properties(laws/linear_lanes_avx512.cpp particle_lanes_avx512.cpp PROPERTIES
                              COMPILE_OPTIONS
                              "${repose_lanes_flags};-mavx2;-mfma;-mavx512f;-mavx512dq;-mavx512vl")
  target_compile_definitions(repose_engine PRIVATE REPOSE_X86_LANES=1)
else()
  target_compile_definitions(repose_engine PRIVATE REPOSE_X86_LANES=0)
endif()
