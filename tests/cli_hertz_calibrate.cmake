# A calibration with the Hertz-Mindlin law (issue 24: calibrations run with any law):
# repose calibrate designs/quick_hertz_calibration.toml --sweep exits 0 with a value of the
# rolling resistance inside its range, and the calibrated configuration keeps the law.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_hertz_calibrate)
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${REPOSE} calibrate ${SOURCE}/designs/quick_hertz_calibration.toml --sweep
                        --out ${dir} --quiet
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "exit code ${code}: ${out} ${err}")
endif()
if(NOT EXISTS ${dir}/calibrated.toml)
  message(FATAL_ERROR "no calibrated.toml: ${out}")
endif()
file(READ ${dir}/calibrated.toml calibrated)
if(NOT calibrated MATCHES "contact_law = \"hertz_mindlin\"")
  message(FATAL_ERROR "calibrated.toml lost the contact law: ${calibrated}")
endif()
string(REGEX MATCH "\nrolling_resistance = ([0-9.e+-]+)" found "${calibrated}")
if(NOT found)
  message(FATAL_ERROR "calibrated.toml has no rolling_resistance: ${calibrated}")
endif()
set(value ${CMAKE_MATCH_1})
if(value LESS 0.05 OR value GREATER 0.8)
  message(FATAL_ERROR "rolling_resistance = ${value} is outside the swept range [0.05, 0.8]")
endif()
message(STATUS "Hertz-Mindlin rolling_resistance = ${value}")
