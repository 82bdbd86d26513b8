# repose measure on the paper's data (Table 1 readings, the Table 2 relation), and repose
# calibrate refusals: two parameters in the automatic mode, a malformed file; both exit 2 and
# create no directory.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_measure_calibrate)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})

execute_process(COMMAND ${REPOSE} measure aor 36.1 35.3 35.3 36.5 35.1 34.8 36.2 35.6 34.5
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "mean = 35.4889 deg" OR NOT out MATCHES "n = 9")
  message(FATAL_ERROR "measure aor: ${code} ${out} ${err}")
endif()

# tau = 0.5 sigma - 3 kPa at 100-400 kPa: mu 0.50, 26.57 degrees.
file(WRITE ${dir}/shear.csv "normal_kpa,shear_kpa\n100,47\n200,97\n300,147\n400,197\n")
execute_process(COMMAND ${REPOSE} measure shear --file ${dir}/shear.csv
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "mu \\(internal friction coefficient\\) = 0.5000"
   OR NOT out MATCHES "atan\\(mu\\) = 26.57")
  message(FATAL_ERROR "measure shear: ${code} ${out} ${err}")
endif()
execute_process(COMMAND ${REPOSE} measure shear --pair 100,50 --pair 200
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "NORMAL,SHEAR")
  message(FATAL_ERROR "a bad --pair must exit 2: ${code} ${err}")
endif()

execute_process(COMMAND ${REPOSE} calibrate ${SOURCE}/designs/pa3200_calibration.toml --out ${dir}/auto
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "not unique")
  message(FATAL_ERROR "two parameters, automatic: expected exit 2 and 'not unique': ${code} ${err}")
endif()
if(EXISTS ${dir}/auto)
  message(FATAL_ERROR "a refused calibration created its directory")
endif()

file(WRITE ${dir}/bad.toml "[calibration]\nbase = \"${SOURCE}/designs/quick_calibration_base.toml\"\ntarget = 30.0\n[[parameter]]\nkey = \"material.rolling_resistance\"\nmin = 0.1\nmax = 0.8\nstep = 0.1\n")
execute_process(COMMAND ${REPOSE} calibrate ${dir}/bad.toml --out ${dir}/bad
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "bad.toml:8: unknown key 'parameter.step'")
  message(FATAL_ERROR "malformed calibration: ${code} ${err}")
endif()
execute_process(COMMAND ${REPOSE} calibrate ${SOURCE}/designs/quick_calibration.toml --dry-run
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "automatic: rolling_resistance in \\[0.05, 0.8\\]")
  message(FATAL_ERROR "dry run: ${code} ${out} ${err}")
endif()
