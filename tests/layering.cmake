# The layers of the source, tested: engine/ never includes study/, and the study's sub-folders
# depend one way (an arrow reads "may include"):
#   common      -> (nothing else of study)
#   stats       -> common
#   aor         -> stats, common
#   shear       -> aor, stats, common
#   doe         -> common
#   export      -> aor, stats, common
#   runner      -> analysis, shear, aor, doe, stats, common
#   analysis    -> doe, stats, common
#   calibration -> runner, shear, aor, stats, doe, common
#   cli         -> anything
# Every folder may include its own files, and every study folder the engine. Reads each
# #include "study/..." and #include "engine/..." under engine/ and study/, and fails naming every
# file and include that breaks the rule. Run as cmake -DROOT=<source dir> -P layering.cmake.
cmake_minimum_required(VERSION 3.20)
set(allowed_common "common")
set(allowed_stats "stats;common")
set(allowed_aor "aor;stats;common")
set(allowed_shear "shear;aor;stats;common")
set(allowed_doe "doe;common")
set(allowed_export "export;aor;stats;common")
set(allowed_runner "runner;analysis;shear;aor;doe;stats;common")
set(allowed_analysis "analysis;doe;stats;common")
set(allowed_calibration "calibration;runner;shear;aor;stats;doe;common")
set(allowed_cli "cli;export;calibration;analysis;runner;shear;aor;doe;stats;common")
set(folders common stats aor shear doe export runner analysis calibration cli)

# Known exceptions, "file -> include", each to be removed with the include it names (none today;
# the test refuses an exception whose include is gone).
set(exceptions "")

file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/engine/*.hpp ${ROOT}/engine/*.cpp
     ${ROOT}/study/*.hpp ${ROOT}/study/*.cpp)
set(broken "")
set(used_exceptions "")
foreach(source IN LISTS sources)
  file(STRINGS ${ROOT}/${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<](study|engine)/")
  string(REGEX MATCH "^[^/]+" layer "${source}")
  if(layer STREQUAL "study")
    string(REGEX REPLACE "^study/([^/]+)/.*" "\\1" folder "${source}")
    if(NOT folder IN_LIST folders)
      list(APPEND broken "${source}: outside the study's sub-folders (${folders})")
      continue()
    endif()
  endif()
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]+)[\">].*" "\\1" included "${line}")
    if(layer STREQUAL "engine")
      if(included MATCHES "^study/")
        list(APPEND broken "${source}: #include \"${included}\" (engine/ never includes study/)")
      endif()
      continue()
    endif()
    if(included MATCHES "^engine/")
      continue()
    endif()
    string(REGEX REPLACE "^study/([^/]+)/.*" "\\1" target "${included}")
    if("${target}" IN_LIST allowed_${folder})
      continue()
    endif()
    if("${source} -> ${included}" IN_LIST exceptions)
      list(APPEND used_exceptions "${source} -> ${included}")
      continue()
    endif()
    string(REPLACE ";" ", " may "${allowed_${folder}}")
    list(APPEND broken "${source}: #include \"${included}\" (study/${folder} may include ${may})")
  endforeach()
endforeach()

foreach(exception IN LISTS exceptions)
  if(NOT exception IN_LIST used_exceptions)
    list(APPEND broken "the exception '${exception}' is gone from the source: remove it here")
  endif()
endforeach()
if(broken)
  list(JOIN broken "\n  " text)
  message(FATAL_ERROR "includes that break the layering:\n  ${text}")
endif()
list(LENGTH sources count)
message(STATUS "layering: ${count} files, includes one way")
