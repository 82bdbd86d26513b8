# repose --help must name every subcommand, and each subcommand's help its key options: the help
# is the command line's documentation, so an option dropped or renamed there fails here.
function(expect_help)
  cmake_parse_arguments(HELP "" "" "ARGS;NAMES" ${ARGN})
  execute_process(COMMAND ${REPOSE} ${HELP_ARGS} --help
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "repose ${HELP_ARGS} --help: exit code ${code}: ${err}")
  endif()
  foreach(name IN LISTS HELP_NAMES)
    string(FIND "${out}" "${name}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "repose ${HELP_ARGS} --help does not name '${name}':\n${out}")
    endif()
  endforeach()
endfunction()

expect_help(NAMES "aor" "run" "merge" "analyze" "calibrate" "measure" "design" "export")
# The exit code of an interrupted, resumable run and the signals that give it.
expect_help(NAMES "130 interrupted by Ctrl-C, SIGTERM or SIGUSR1" "resumable")
expect_help(ARGS aor NAMES "config" "--set" "--seed" "--out" "--force" "--vtk-every" "--threads" "--quiet"
                           "--defaults" "--checkpoint-every")
expect_help(ARGS run NAMES "design" "--jobs" "--replicates" "--out" "--dry-run" "--shard")
expect_help(ARGS merge NAMES "design" "shards" "--out")
expect_help(ARGS analyze NAMES "design" "--responses" "--pool" "--pool-below-one" "--missing")
expect_help(ARGS calibrate NAMES "file" "--sweep" "--jobs" "--dry-run")
expect_help(ARGS measure NAMES "aor" "shear")
expect_help(ARGS measure aor NAMES "readings" "--file" "--dump" "--config" "--set" "--out")
expect_help(ARGS export NAMES "lammps")
expect_help(ARGS export lammps NAMES "config" "--set" "--seed" "--out" "material.hamaker")
expect_help(ARGS design NAMES "list" "show")
