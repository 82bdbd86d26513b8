# GoogleTest suite, run by ctest. The AOR scenarios run the whole procedure (seconds each) and are
# labelled "scenario".
include(GoogleTest)

add_executable(engine_tests
  test_collision.cpp
  test_hertz_mindlin.cpp
  test_energy.cpp
  test_friction_rolling.cpp
  test_space3.cpp
  test_threads.cpp
  test_world_state.cpp
  test_van_der_waals.cpp
  test_vector_path.cpp
  test_wall_lanes.cpp
  test_world.cpp
  test_world3.cpp)
target_link_libraries(engine_tests PRIVATE repose_engine GTest::gtest_main repose_warnings)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS engine)

add_executable(study_tests
  test_analysis.cpp
  test_axis_ticks.cpp
  test_aor_checkpoint.cpp
  test_aor_measure.cpp
  test_blowup_guard.cpp
  test_config.cpp
  test_cone_measure.cpp
  test_plausibility.cpp
  test_aor_directory.cpp
  test_csv.cpp
  test_cost_estimate.cpp
  test_design.cpp
  test_heap_places.cpp
  test_lammps_export.cpp
  test_lammps_export3d.cpp
  test_calibration_file.cpp
  test_column_assignment.cpp
  test_measurements.cpp
  test_noisy_root.cpp
  test_target_set.cpp
  test_joint_solution.cpp
  test_orthogonal_array.cpp
  test_packing.cpp
  test_psd.cpp
  test_shear.cpp
  test_sphere_packing.cpp)
target_link_libraries(study_tests PRIVATE repose_study GTest::gtest_main repose_warnings)
target_compile_definitions(study_tests PRIVATE REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(study_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS study)

add_executable(scenario_tests test_aor3d.cpp test_aor_cohesive.cpp test_aor_scenario.cpp test_calibration.cpp test_study_runner.cpp)
target_link_libraries(scenario_tests PRIVATE repose_study GTest::gtest_main repose_warnings)
target_compile_definitions(scenario_tests PRIVATE REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scenario_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scenario TIMEOUT 300)

# The virtual shear test end to end on a small box (a second or two a run, about 15 s in all).
add_executable(shear_tests test_shear_scenario.cpp)
target_link_libraries(shear_tests PRIVATE repose_study GTest::gtest_main repose_warnings)
gtest_discover_tests(shear_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scenario TIMEOUT 300)

# The tests labelled "slow" (ctest -LE slow leaves them out) have executables of their own, built
# only on request: cmake --build build --target slow_tests (scripts/test.sh with REPOSE_SLOW=1, and
# CI's slow stage, do it), so that the README's test command does not build what it does not run.
#
# The shipped quick calibration, automatic and sweep, agree (about 100 simulations: 2 to 8 minutes
# on two cores).
add_executable(calibration_agreement_tests EXCLUDE_FROM_ALL test_calibration_agreement.cpp)
target_link_libraries(calibration_agreement_tests PRIVATE repose_study GTest::gtest_main
                      repose_warnings)
target_compile_definitions(calibration_agreement_tests PRIVATE
                           REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One test each: added by name, because gtest_discover_tests cannot give a test two labels.
add_test(NAME CalibrationAgreement.QuickCalibrationAutomaticAndSweepAgreeWithinTheirUncertainties
         COMMAND calibration_agreement_tests)
set_tests_properties(CalibrationAgreement.QuickCalibrationAutomaticAndSweepAgreeWithinTheirUncertainties
                     PROPERTIES LABELS slow TIMEOUT 1200)

# The joint calibration recovers known parameters on the quick configuration (160 simulations of
# two tests: about 4 minutes on two cores).
add_executable(joint_calibration_tests EXCLUDE_FROM_ALL test_joint_calibration.cpp)
target_link_libraries(joint_calibration_tests PRIVATE repose_study GTest::gtest_main
                      repose_warnings)
target_compile_definitions(joint_calibration_tests PRIVATE
                           REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME JointCalibration.TheAnswerHoldsTheParametersThatMadeTheTargets
         COMMAND joint_calibration_tests)
set_tests_properties(JointCalibration.TheAnswerHoldsTheParametersThatMadeTheTargets
                     PROPERTIES LABELS slow TIMEOUT 1200)
add_custom_target(slow_tests DEPENDS calibration_agreement_tests joint_calibration_tests)

# The layers of the source: engine/ never includes study/, study's sub-folders depend one way
# (tests/layering.cmake names each include that breaks it).
add_test(NAME study.layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                                     -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
set_tests_properties(study.layering PROPERTIES LABELS study)

# The command line end to end: help, a bad configuration refused with exit code 2, the quick test.
add_test(NAME cli.help
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_help.cmake)
add_test(NAME cli.bad_config_exits_2
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_config.cmake)
add_test(NAME cli.quick_run
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_quick_run.cmake)
add_test(NAME cli.bad_design_exits_2
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_design.cmake)
add_test(NAME cli.analyze_table8
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_analyze.cmake)
add_test(NAME cli.labels_with_commas_quotes_and_failed
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_labels.cmake)
add_test(NAME cli.shear_quick
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_shear.cmake)
add_test(NAME cli.measure_and_calibrate
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_measure_calibrate.cmake)
add_test(NAME cli.hertz_calibrate
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_hertz_calibrate.cmake)
add_test(NAME cli.inputs_directories_and_plausibility
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_inputs.cmake)
add_test(NAME cli.kill_and_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:repose>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kill_resume)
add_test(NAME cli.aor_interrupt_and_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/aor_resume.sh $<TARGET_FILE:repose>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/aor_resume)
add_test(NAME cli.disk_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_errors.sh $<TARGET_FILE:repose>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/disk_errors)
add_test(NAME cli.lammps_export_and_measure
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_lammps_export.cmake)
# LAMMPS runs an exported deck (skipped, exit 77, where lmp is not installed).
add_test(NAME cli.lammps_deck_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_deck_runs.sh $<TARGET_FILE:repose>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.lammps_hertz_deck_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_deck_runs.sh $<TARGET_FILE:repose>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} hertz_mindlin)
add_test(NAME cli.lammps_deck3d_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_deck_runs.sh $<TARGET_FILE:repose>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} space)
set_tests_properties(cli.lammps_deck_runs cli.lammps_hertz_deck_runs cli.lammps_deck3d_runs
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME cli.flat_heap_and_failed_run
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_flat_and_failed.cmake)
set_tests_properties(cli.help cli.bad_config_exits_2 cli.quick_run cli.shear_quick cli.bad_design_exits_2
                     cli.analyze_table8 cli.labels_with_commas_quotes_and_failed
                     cli.measure_and_calibrate cli.hertz_calibrate cli.inputs_directories_and_plausibility
                     cli.kill_and_resume cli.aor_interrupt_and_resume
                     cli.disk_errors cli.flat_heap_and_failed_run cli.lammps_export_and_measure
                     cli.lammps_deck_runs cli.lammps_hertz_deck_runs cli.lammps_deck3d_runs
                     PROPERTIES LABELS cli)

# The MPI build: mpirun -np 2 on the tiny study equals the local run (tests/cli_mpi.cmake).
if(REPOSE_MPI)
  set(repose_mpi_flags "")
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpi_version
                  ERROR_QUIET)
  if(mpi_version MATCHES "Open MPI|OpenRTE")
    # Two ranks on a machine of any size; CI runs as root.
    set(repose_mpi_flags "--oversubscribe --allow-run-as-root")
  endif()
  add_test(NAME cli.mpi_matches_local
           COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DMPIEXEC=${MPIEXEC_EXECUTABLE} "-DMPIFLAGS=${repose_mpi_flags}"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_mpi.cmake)
  set_tests_properties(cli.mpi_matches_local PROPERTIES LABELS "cli;mpi" TIMEOUT 300)
  # SIGTERM on both ranks, SIGUSR1 to mpirun and to a local run, resumed with -np 2, locally and
  # with -np 1: runs.csv equals an uninterrupted run's (tests/mpi_interrupt_resume.sh).
  add_test(NAME cli.mpi_interrupt_and_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_interrupt_resume.sh ${MPIEXEC_EXECUTABLE}
                   "${repose_mpi_flags}" $<TARGET_FILE:repose> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_interrupt_resume)
  set_tests_properties(cli.mpi_interrupt_and_resume PROPERTIES LABELS "cli;mpi" TIMEOUT 300)
endif()

# A 3D study locally, as merged shards and under MPI: one runs.csv (tests/cli_study3d.cmake).
set(repose_study3d_mpi "")
if(REPOSE_MPI)
  set(repose_study3d_mpi -DMPIEXEC=${MPIEXEC_EXECUTABLE} "-DMPIFLAGS=${repose_mpi_flags}")
endif()
add_test(NAME cli.study3d_shards_and_mpi
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose> -DSOURCE=${PROJECT_SOURCE_DIR}
                 ${repose_study3d_mpi} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_study3d
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_study3d.cmake)
set_tests_properties(cli.study3d_shards_and_mpi PROPERTIES LABELS "cli;slow" TIMEOUT 600)

# The documentation (docs/development.md, "Documentation"): docs/configuration.md embeds the
# output of `repose aor --defaults` (regenerate: scripts/docs.sh, i.e. the target `docs`), every
# relative link in README.md and docs/ resolves, and their ```sh blocks run as written (those
# marked "not run" are checked by bash -n and for the files they name).
add_test(NAME docs.configuration_matches_defaults
         COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/configuration.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_configuration.cmake)
add_test(NAME docs.links_resolve
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.sh links ${PROJECT_SOURCE_DIR})
add_test(NAME docs.commands_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.sh commands ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:repose> ${CMAKE_CURRENT_BINARY_DIR}/docs_commands)
set_tests_properties(docs.configuration_matches_defaults docs.links_resolve docs.commands_run
                     PROPERTIES LABELS docs)
set_tests_properties(docs.commands_run PROPERTIES TIMEOUT 300)
add_custom_target(docs
                  COMMAND ${CMAKE_COMMAND} -DREPOSE=$<TARGET_FILE:repose>
                          -DDOC=${PROJECT_SOURCE_DIR}/docs/configuration.md -DMODE=update
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_configuration.cmake
                  COMMENT "docs/configuration.md: the key table from repose aor --defaults"
                  VERBATIM)
add_dependencies(docs repose)
