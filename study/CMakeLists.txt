# The study layer: test configurations, size distributions, the virtual AOR test, outputs and the
# repose command line.
add_library(repose_study
  aor_measure.cpp
  orthogonal_array.cpp
  aor_output.cpp
  aor_checkpoint.cpp
  aor_test.cpp
  analysis.cpp
  analysis_report.cpp
  calibration.cpp
  calibration_file.cpp
  calibration_report.cpp
  measurements.cpp
  noisy_root.cpp
  f_distribution.cpp
  atomic_file.cpp
  blowup_guard.cpp
  design.cpp
  packing.cpp
  psd.cpp
  study_runner.cpp
  test_config.cpp)
target_include_directories(repose_study PUBLIC ${PROJECT_SOURCE_DIR})

# The build fingerprint (study/build_fingerprint.hpp): checkpoints continue only in a build of the
# same sources, compiler and options, the only builds that continue a trajectory bit for bit.
file(GLOB_RECURSE repose_trajectory_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/engine/*.cpp ${PROJECT_SOURCE_DIR}/engine/*.hpp
     ${PROJECT_SOURCE_DIR}/study/*.cpp ${PROJECT_SOURCE_DIR}/study/*.hpp)
string(REPLACE ";" "|" repose_fingerprint_sources "${repose_trajectory_sources}")
get_directory_property(repose_options DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
string(TOUPPER "${CMAKE_BUILD_TYPE}" repose_build_type)
string(REPLACE ";" " " repose_options "${repose_options}")
set(repose_compiler "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} / ${CMAKE_BUILD_TYPE} \
/ ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${repose_build_type}} / ${repose_options} \
/ IPO ${CMAKE_INTERPROCEDURAL_OPTIMIZATION}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/build_fingerprint.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_fingerprint.cpp
          -DROOT=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} "-DCOMPILER=${repose_compiler}"
          "-DSOURCES=${repose_fingerprint_sources}" -P ${PROJECT_SOURCE_DIR}/cmake/build_fingerprint.cmake
  DEPENDS ${repose_trajectory_sources} ${PROJECT_SOURCE_DIR}/cmake/build_fingerprint.cmake
  COMMENT "Fingerprinting the build (checkpoints)"
  VERBATIM)
target_sources(repose_study PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/build_fingerprint.cpp)
find_package(Threads REQUIRED)
target_link_libraries(repose_study PUBLIC repose_engine GSL::gsl tomlplusplus::tomlplusplus
                      Threads::Threads PRIVATE repose_warnings)

add_executable(repose main.cpp)
target_link_libraries(repose PRIVATE repose_study CLI11::CLI11 repose_warnings)

# -DREPOSE_MPI=ON: mpirun -n N repose run DESIGN spreads a study's jobs over the ranks.
if(REPOSE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(repose_study PRIVATE mpi_study.cpp)
  target_link_libraries(repose_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(repose_study PUBLIC REPOSE_WITH_MPI)
endif()
