# A flat heap is a result and a failed run shows its pile (issues 22 and 26):
#  - a study with a frictionless level (friction and rolling resistance 0 on particles and walls)
#    runs every job to a result and analyses (report.md), runs.csv has the heap column;
#  - repose aor on a run that cannot be measured (5 mm contour columns: two on the 14 mm plate)
#    exits 1, writes no result.csv, and writes pile.svg and profile.csv marked as failed; so
#    does a blow-up.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_flat_and_failed)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
file(COPY ${SOURCE}/tests/data/tiny_base.toml DESTINATION ${dir})
file(WRITE ${dir}/frictionless.toml "[study]
name = \"frictionless\"
base = \"tiny_base.toml\"
array = \"full_factorial\"
replicates = 2
[[factor]]
name = \"mu\"
levels = [
  { label = \"frictionless\", set = { \"material.friction\" = 0.0, \"material.wall_friction\" = 0.0, \"material.rolling_resistance\" = 0.0, \"material.wall_rolling_resistance\" = 0.0 } },
  { label = \"paper\", set = { \"material.friction\" = 0.5 } },
]
")
execute_process(COMMAND ${REPOSE} run ${dir}/frictionless.toml --out ${dir}/study --quiet --jobs 2
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "repose run with a frictionless level: exit code ${code}: ${out} ${err}")
endif()
file(READ ${dir}/study/runs.csv runs)
if(runs MATCHES ",failed," OR NOT runs MATCHES ",heap,")
  message(FATAL_ERROR "every run must be measured, with the heap column:\n${runs}")
endif()
if(NOT EXISTS ${dir}/study/report.md)
  message(FATAL_ERROR "the study was not analysed: no report.md\n${out}\n${err}")
endif()
# A frictionless job's heap is flat (its replicate 2 keeps a sliver of flank), and the report
# says which jobs.
file(READ ${dir}/study/report.md report)
if(NOT runs MATCHES ",flat," OR NOT report MATCHES "Flat heaps[.]\\*\\* 1 job\\(s\\) \\(run/replicate 1/1\\)")
  message(FATAL_ERROR "report.md must list the flat heaps of runs.csv:\n${runs}\n${report}")
endif()

execute_process(COMMAND ${REPOSE} aor ${dir}/tiny_base.toml --set measure.column_width=5e-3
                        --out ${dir}/failed --quiet --checkpoint-every 0
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "an unmeasurable heap must exit 1, gave ${code}: ${err}")
endif()
if(EXISTS ${dir}/failed/result.csv)
  message(FATAL_ERROR "a failed run wrote result.csv")
endif()
file(READ ${dir}/failed/pile.svg svg)
if(NOT svg MATCHES "FAILED run, no result: the heap could not be measured: the plate holds only 2")
  message(FATAL_ERROR "pile.svg is not marked as failed: ${svg}")
endif()
file(STRINGS ${dir}/failed/profile.csv profile)
list(GET profile 0 first)
list(GET profile 1 second)
if(NOT first MATCHES "^# failed run: the heap could not be measured" OR NOT second STREQUAL "x_m,height_m,occupied")
  message(FATAL_ERROR "profile.csv is not marked as failed: ${first} / ${second}")
endif()

# A blow-up (solver.blowup_speed set below what the lift produces) also shows its pile.
execute_process(COMMAND ${REPOSE} aor ${dir}/tiny_base.toml --set solver.blowup_speed=0.01
                        --out ${dir}/blowup --quiet --checkpoint-every 0
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 1 OR EXISTS ${dir}/blowup/result.csv)
  message(FATAL_ERROR "a blow-up must exit 1 without result.csv, gave ${code}: ${err}")
endif()
file(READ ${dir}/blowup/pile.svg svg)
file(READ ${dir}/blowup/profile.csv profile)
if(NOT svg MATCHES "FAILED run, no result: numerical blow-up" OR
   NOT profile MATCHES "^# failed run: numerical blow-up")
  message(FATAL_ERROR "the blow-up's pile.svg and profile.csv are not marked as failed")
endif()
