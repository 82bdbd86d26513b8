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
# The same results analysed with a changed design (another value under the same label, then
# another replicate count): refused, naming what differs (issue 26).
file(READ ${SOURCE}/tests/data/labels_study.toml design)
file(COPY ${SOURCE}/tests/data/tiny_base.toml DESTINATION ${dir}_changed)
string(REPLACE "\"material.rolling_resistance\" = 0.5" "\"material.rolling_resistance\" = 0.7"
               changed "${design}")
file(WRITE ${dir}_changed/labels_study.toml "${changed}")
execute_process(COMMAND ${REPOSE} analyze ${dir}_changed/labels_study.toml --out ${dir}
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 2 OR NOT err MATCHES "fingerprint.txt differs\\): the plan differs: .*material.rolling_resistance = 0.7")
  message(FATAL_ERROR "analyze of a changed design: exit ${code}\n${out}\n${err}")
endif()
string(REPLACE "replicates = 2" "replicates = 3" changed "${design}")
file(WRITE ${dir}_changed/labels_study.toml "${changed}")
execute_process(COMMAND ${REPOSE} analyze ${dir}_changed/labels_study.toml --out ${dir}
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 2 OR NOT err MATCHES "a differently sized design: the results have 8 jobs")
  message(FATAL_ERROR "analyze of a larger design: exit ${code}\n${out}\n${err}")
endif()
