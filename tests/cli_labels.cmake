# repose run and repose analyze on a design whose level labels hold a comma, quotes, and the word
# "failed" (tests/data/labels_study.toml): every job succeeds, and the analysis finds every run.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_labels)
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${REPOSE} run ${SOURCE}/tests/data/labels_study.toml --out ${dir} --quiet
                        --jobs 2
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 0 OR NOT out MATCHES "8 of 8 jobs finished \\(0 failed\\)")
  message(FATAL_ERROR "repose run: exit ${code}\n${out}\n${err}")
endif()
file(REMOVE ${dir}/report.md)
execute_process(COMMAND ${REPOSE} analyze ${SOURCE}/tests/data/labels_study.toml --out ${dir}
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 0 OR NOT out MATCHES "Range analysis of aor_mean_deg \\(4 runs x 2\\)")
  message(FATAL_ERROR "repose analyze: exit ${code}\n${out}\n${err}")
endif()
file(READ ${dir}/report.md report)
string(FIND "${report}" "| 4 | the \"fine\" cut | ok |" at)
if(at EQUAL -1)
  message(FATAL_ERROR "report.md lacks run 4's labels:\n${report}")
endif()
