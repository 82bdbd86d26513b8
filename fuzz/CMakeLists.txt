# Fuzz targets for the input readers (one per file kind, checkpoints included). With -DREPOSE_FUZZ=ON (clang) they are
# libFuzzer binaries, run by scripts/fuzz.sh; otherwise each is built with a replay driver and
# ctest replays the seeds and the regression corpus (tests/fuzz_corpus/<target>/) through it.
set(corpus ${PROJECT_SOURCE_DIR}/tests/fuzz_corpus)
set(seeds_config ${corpus}/config ${PROJECT_SOURCE_DIR}/designs/quick.toml
    ${PROJECT_SOURCE_DIR}/designs/pa3200_base.toml ${PROJECT_SOURCE_DIR}/designs/quickstart_base.toml
    ${PROJECT_SOURCE_DIR}/designs/quick_calibration_base.toml
    ${PROJECT_SOURCE_DIR}/designs/quick_hertz_calibration_base.toml ${PROJECT_SOURCE_DIR}/tests/data/tiny_base.toml)
set(seeds_design ${corpus}/design ${PROJECT_SOURCE_DIR}/designs/pa3200_l8.toml
    ${PROJECT_SOURCE_DIR}/designs/quickstart.toml)
set(seeds_array_csv ${corpus}/array_csv)
set(seeds_responses ${corpus}/responses ${PROJECT_SOURCE_DIR}/designs/pa3200_table8.csv)
set(seeds_checkpoint ${corpus}/checkpoint)

foreach(target config design array_csv responses checkpoint)
  if(REPOSE_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
    if(REPOSE_BUILD_TESTS)
      add_test(NAME fuzz.replay_${target} COMMAND fuzz_${target} ${seeds_${target}})
      set_tests_properties(fuzz.replay_${target} PROPERTIES LABELS fuzz)
    endif()
  endif()
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE repose_study repose_warnings)
  target_compile_definitions(fuzz_${target} PRIVATE REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
