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
