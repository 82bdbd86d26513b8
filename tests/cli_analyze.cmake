# repose analyze on the paper's Table 8 responses: exit 0, anova.csv and report.md with the
# corrected numbers (DOMAIN.md section 1), and a refusal of a malformed responses file.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_analyze)
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${REPOSE} analyze ${SOURCE}/designs/pa3200_l8.toml
                        --responses ${SOURCE}/designs/pa3200_table8.csv --pool B --out ${dir}
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "exit code ${code}: ${err}")
endif()
file(READ ${dir}/anova.csv anova)
string(FIND "${anova}" "source,ss,df,ms,f,p,F_0.01,F_0.05,F_0.10,F_0.25" header_at)
if(NOT header_at EQUAL 0)
  message(FATAL_ERROR "anova.csv header: ${anova}")
endif()
foreach(expected "\nA,7.9914375,3,2.6638125,5.08252" "\nB,0.3160125,1,0.3160125,0.60294"
                 "\nerror (empty columns),1.5723375,3,0.5241125,"
                 "\nA,7.9914375,3,2.6638125,5.642624513,0.06396322392")
  string(FIND "${anova}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "anova.csv lacks '${expected}':\n${anova}")
  endif()
endforeach()
file(READ ${dir}/report.md report)
if(NOT report MATCHES "p = 0.107: significant at alpha = 0.25 but not at alpha = 0.1")
  message(FATAL_ERROR "report.md does not say A is not significant at 0.10 against F(3, 3)")
endif()
file(WRITE ${dir}/bad.csv "run,aor\n1,32.8\n2,x\n")
execute_process(COMMAND ${REPOSE} analyze ${SOURCE}/designs/pa3200_l8.toml --responses ${dir}/bad.csv
                        --out ${dir}/bad
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 2 OR NOT err MATCHES "bad.csv:3: column aor: \"x\" is not a number")
  message(FATAL_ERROR "a malformed responses file: exit ${code}, ${err}")
endif()
