# repose aor on a configuration with an unknown key must exit 2 with file, line and key, and leave
# no result.csv.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_config)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/bad.toml "[material]\ndensity = 1000.0\nfricton = 0.4\n")
execute_process(COMMAND ${REPOSE} aor ${dir}/bad.toml --out ${dir}/out
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${code}: ${err}")
endif()
if(NOT err MATCHES "bad.toml:3: unknown key 'material.fricton' \\(did you mean 'material.friction'\\?\\)")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
if(EXISTS ${dir}/out/result.csv)
  message(FATAL_ERROR "a result.csv was written for a refused configuration")
endif()
