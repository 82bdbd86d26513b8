# repose export lammps and repose measure aor --dump, without LAMMPS: van der Waals and
# Hertz-Mindlin's cdt rolling model are refused naming the key and nothing is written; an export with material.hamaker = 0 writes the deck, its
# data file (one atom line per disk) and config.toml; a dump of a 30-degree lattice heap measures
# to 30 degrees by the contour method and writes the heap's columns; bad dumps and readings with
# --dump exit 2. (LAMMPS running the deck: tests/lammps_deck_runs.sh.)
set(dir ${WORK}/cli_lammps_export)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})

execute_process(COMMAND ${REPOSE} export lammps ${SOURCE}/designs/quick.toml --out ${dir}/vdw
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "quick.toml:14: material.hamaker = 6.5e-20 cannot be exported"
   OR EXISTS ${dir}/vdw)
  message(FATAL_ERROR "van der Waals must be refused with exit 2, naming the key: ${code} ${err}")
endif()

# Hertz-Mindlin's constant-torque rolling model has no LAMMPS counterpart: refused, nothing written.
execute_process(COMMAND ${REPOSE} export lammps ${SOURCE}/designs/quick.toml --set material.hamaker=0
                        --set material.contact_law=hertz_mindlin --set material.mass_model=sphere
                        --set material.rolling_model=cdt --out ${dir}/cdt
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "material.rolling_model = \"cdt\" cannot be exported"
   OR EXISTS ${dir}/cdt)
  message(FATAL_ERROR "cdt must be refused with exit 2, naming the key: ${code} ${err}")
endif()

execute_process(COMMAND ${REPOSE} export lammps ${SOURCE}/designs/quick.toml --set material.hamaker=0
                        --seed 3 --out ${dir}/deck
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "\\(([0-9]+) disks, seed 3")
  message(FATAL_ERROR "export: ${code} ${out} ${err}")
endif()
set(disks ${CMAKE_MATCH_1})
if(NOT err MATCHES "warning: material.effective_modulus: Repose's kn")
  message(FATAL_ERROR "the modulus form must be said to be approximate: ${err}")
endif()
file(STRINGS ${dir}/deck/aor.data atom_lines REGEX "^[0-9]+ 1 ")
list(LENGTH atom_lines atoms)
file(READ ${dir}/deck/in.aor deck)
if(NOT atoms EQUAL disks OR NOT deck MATCHES "read_data aor.data" OR NOT deck MATCHES "write_dump"
   OR NOT EXISTS ${dir}/deck/config.toml)
  message(FATAL_ERROR "the deck: ${atoms} atom lines for ${disks} disks\n${deck}")
endif()

# A heap of 20 um disks on a 40 um square lattice, its flanks at atan(0.577) = 30.0 degrees, on
# the default 4 mm plate; the columns in another order than the measurement's.
set(lines "")
set(n 0)
foreach(j RANGE 0 40)
  math(EXPR y "20 + 40 * ${j}")
  foreach(i RANGE 0 99)
    math(EXPR x "-1980 + 40 * ${i}")
    set(ax ${x})
    if(x LESS 0)
      math(EXPR ax "-(${x})")
    endif()
    math(EXPR top "1000 * (${y} + 20)")
    math(EXPR flank "577 * (2000 - ${ax})")
    if(top LESS_EQUAL flank)
      math(EXPR n "${n} + 1")
      string(APPEND lines "${y}e-6 ${n} 20e-6 ${x}e-6\n")
    endif()
  endforeach()
endforeach()
file(WRITE ${dir}/heap.dump "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n${n}\nITEM: BOX BOUNDS ff ff pp\n-0.01 0.01\n-0.01 0.01\n-0.5 0.5\nITEM: ATOMS y id radius x\n${lines}")
execute_process(COMMAND ${REPOSE} measure aor --dump ${dir}/heap.dump --out ${dir}/measured
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "^AOR (2[9]|30)\\.[0-9]+ deg" OR NOT out MATCHES "${n} disks in")
  message(FATAL_ERROR "measure aor --dump of the 30-degree heap: ${code} ${out} ${err}")
endif()
string(REGEX MATCH "^AOR ([0-9.]+)" _ "${out}")
if(CMAKE_MATCH_1 LESS 29.3 OR CMAKE_MATCH_1 GREATER 30.7)
  message(FATAL_ERROR "the 30-degree heap measured ${CMAKE_MATCH_1} degrees")
endif()
file(READ ${dir}/measured/result.csv csv)
if(NOT csv MATCHES "^aor_mean_deg,aor_left_deg," OR NOT csv MATCHES "dump_particles,dump_timestep\n"
   OR NOT EXISTS ${dir}/measured/pile.svg)
  message(FATAL_ERROR "measured result.csv: ${csv}")
endif()

file(WRITE ${dir}/bad.dump "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y\n1 0 0\n")
execute_process(COMMAND ${REPOSE} measure aor --dump ${dir}/bad.dump
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "bad.dump:5: the ATOMS columns lack 'radius'")
  message(FATAL_ERROR "a dump without radius must exit 2 naming the line: ${code} ${err}")
endif()
# With a 3D configuration the dump is read as spheres: the 2D heap's dump has no z column.
execute_process(COMMAND ${REPOSE} measure aor --dump ${dir}/heap.dump
                        --config ${SOURCE}/designs/quick3d.toml
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "heap.dump:9: the ATOMS columns lack 'z' \\(the measurement of spheres")
  message(FATAL_ERROR "a 3D measurement of a dump without z must exit 2 naming the line: ${code} ${err}")
endif()
execute_process(COMMAND ${REPOSE} measure aor 30 31 --dump ${dir}/heap.dump
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "not both")
  message(FATAL_ERROR "readings with --dump must exit 2: ${code} ${err}")
endif()
