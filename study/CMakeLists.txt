# The study layer: test configurations, size distributions, the virtual AOR test, outputs and the
# repose command line.
add_library(repose_study
  # common/: files written atomically, plot axes' ticks, CSV, TOML reading, the input error, the build fingerprint
  common/atomic_file.cpp
  common/axis_ticks.cpp
  common/csv.cpp
  # stats/: the F distribution, measurements with their intervals, root finding on noisy responses
  stats/f_distribution.cpp
  stats/measurements.cpp
  stats/noisy_root.cpp
  stats/target_set.cpp
  stats/response_surface.cpp
  stats/joint_solution.cpp
  # aor/: the angle-of-repose test (configuration, size distributions, packing, the procedure,
  # the measurement, outputs, checkpoints, the blow-up guard)
  aor/test_config.cpp
  aor/config_keys.cpp
  aor/config_validation.cpp
  aor/plausibility.cpp
  aor/psd.cpp
  aor/packing.cpp
  aor/test_world.cpp
  aor/aor_test.cpp
  aor/aor_measure.cpp
  aor/cone_measure.cpp
  aor/sphere_packing.cpp
  aor/aor_output.cpp
  aor/aor_checkpoint.cpp
  aor/blowup_guard.cpp
  # shear/: the virtual direct shear test (settings, box, servo, procedure, Mohr-Coulomb fit,
  # outputs)
  shear/shear_settings.cpp
  shear/shear_box.cpp
  shear/shear_test.cpp
  shear/mohr_coulomb.cpp
  shear/shear_output.cpp
  # export/: the AOR test as a LAMMPS deck, and LAMMPS dumps read back
  export/lammps_granular.cpp
  export/lammps_hertz_mindlin.cpp
  export/lammps_data.cpp
  export/lammps_deck.cpp
  export/dump_measurement.cpp
  export/lammps_dump.cpp
  # doe/: orthogonal arrays and the assignment of factors to their columns
  doe/orthogonal_array.cpp
  doe/column_assignment.cpp
  # runner/: design files and the study runner
  runner/design.cpp
  runner/study_runner.cpp
  runner/runs_table.cpp
  runner/study_directory.cpp
  runner/aor_directory.cpp
  runner/study_jobs.cpp
  runner/checkpointed_run.cpp
  runner/study_analysis.cpp
  runner/test_kind.cpp
  # analysis/: range analysis, ANOVA and their report
  analysis/analysis.cpp
  analysis/analysis_report.cpp
  # calibration/: calibration files, the calibration and its report
  calibration/calibration.cpp
  calibration/calibration_file.cpp
  calibration/calibration_report.cpp
  calibration/joint_calibration.cpp
  calibration/joint_report.cpp)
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

add_executable(repose cli/main.cpp cli/aor_command.cpp cli/shear_command.cpp cli/study_commands.cpp
               cli/data_commands.cpp cli/export_command.cpp)
target_link_libraries(repose PRIVATE repose_study CLI11::CLI11 repose_warnings)

# -DREPOSE_MPI=ON: mpirun -n N repose run DESIGN spreads a study's jobs over the ranks.
if(REPOSE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(repose_study PRIVATE runner/mpi_study.cpp)
  target_link_libraries(repose_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(repose_study PUBLIC REPOSE_WITH_MPI)
endif()
