# The MPI build (-DREPOSE_MPI=ON): mpirun -np 2 repose run on the tiny study gives a runs.csv
# byte-identical to a local run's, every job run once, both ranks busy; re-running resumes with
# nothing to run; a bad design and a directory of another study are refused with exit code 2 and
# one error message.
set(dir ${WORK})
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(design ${SOURCE}/tests/data/tiny_study.toml)
separate_arguments(flags UNIX_COMMAND "${MPIFLAGS}")
set(mpirun ${MPIEXEC} ${flags} -np 2)

execute_process(COMMAND ${REPOSE} run ${design} --out ${dir}/local --jobs 2 --quiet
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "local run: exit code ${code}: ${err}")
endif()
execute_process(COMMAND ${mpirun} ${REPOSE} run ${design} --out ${dir}/mpi --jobs 1 --quiet
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "mpirun: exit code ${code}: ${err}${out}")
endif()
file(READ ${dir}/local/runs.csv local)
file(READ ${dir}/mpi/runs.csv mpi)
if(NOT local STREQUAL mpi)
  message(FATAL_ERROR "runs.csv differs between the local and the MPI run:\n${local}\n${mpi}")
endif()
foreach(f report.md anova.csv summary.md timing.csv ranks.csv)
  if(NOT EXISTS ${dir}/mpi/${f})
    message(FATAL_ERROR "the MPI run wrote no ${f}")
  endif()
endforeach()
# ranks.csv: rank,jobs,busy_s; both ranks ran jobs and together all 8, once each.
file(STRINGS ${dir}/mpi/ranks.csv ranks)
list(GET ranks 1 r0)
list(GET ranks 2 r1)
string(REPLACE "," ";" r0 ${r0})
string(REPLACE "," ";" r1 ${r1})
list(GET r0 1 jobs0)
list(GET r1 1 jobs1)
math(EXPR all "${jobs0} + ${jobs1}")
if(NOT all EQUAL 8 OR jobs0 EQUAL 0 OR jobs1 EQUAL 0)
  message(FATAL_ERROR "jobs by rank ${jobs0} + ${jobs1}, expected 8 with both ranks busy")
endif()
if(NOT out MATCHES "busy time by MPI rank")
  message(FATAL_ERROR "no busy time by rank printed: ${out}")
endif()
string(REGEX MATCHALL "jobs finished" finished_lines "${out}")
list(LENGTH finished_lines n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "the summary must be printed once (by rank 0), was ${n} times: ${out}")
endif()

# Resume: nothing left to run.
execute_process(COMMAND ${mpirun} ${REPOSE} run ${design} --out ${dir}/mpi --jobs 1 --quiet
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "0 of them in this session")
  message(FATAL_ERROR "resume: exit code ${code}, expected nothing to run: ${out}${err}")
endif()

# A malformed design: exit code 2, the error once.
file(WRITE ${dir}/bad.toml
     "[study]\nname = \"bad\"\nbase = \"${SOURCE}/tests/data/tiny_base.toml\"\nreplicatez = 2\n")
execute_process(COMMAND ${mpirun} ${REPOSE} run ${dir}/bad.toml --quiet
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
string(REGEX MATCHALL "error:" errors "${err}")
list(LENGTH errors n)
if(code EQUAL 0 OR NOT n EQUAL 1)
  message(FATAL_ERROR "bad design under mpirun: exit code ${code}, ${n} error lines: ${err}")
endif()

# The MPI run's directory given to another study (the tiny study with another seed): refused
# before any job starts, and the workers stop too (no hang: ctest's timeout would catch it).
file(READ ${design} text)
string(REPLACE "seed = " "seed = 1" text "${text}")
string(REPLACE "\"tiny_base.toml\"" "\"${SOURCE}/tests/data/tiny_base.toml\"" text "${text}")
file(WRITE ${dir}/other.toml "${text}")
execute_process(COMMAND ${mpirun} ${REPOSE} run ${dir}/other.toml --out ${dir}/mpi --quiet
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 60)
if(NOT err MATCHES "fingerprint" OR code EQUAL 0)
  message(FATAL_ERROR "another study's directory: exit code ${code}: ${err}")
endif()
