# Results are never silently lost or mixed, and implausible inputs are named:
# - repose aor refuses a directory holding another configuration's results (exit 2, naming the
#   keys that differ, the result left as it was) unless --force, and never writes into a study's
#   directory, even with --force;
# - repose run --dry-run into another study's directory warns as the real run would refuse;
# - repose aor prints the plausibility warnings before it runs;
# - options: --seed -1 blames --seed, --replicates 0 gives a short message, --quiet prints only the
#   result, --pool naming every factor is refused, --help says what --jobs 0 means;
# - repose aor --dry-run prints the estimate and writes nothing; shear, export, a shear study and
#   a joint calibration refuse a 3D configuration.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_inputs)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(tiny ${SOURCE}/tests/data/tiny_base.toml)

function(repose_run)
  cmake_parse_arguments(R "" "CODE" "ARGS" ${ARGN})
  execute_process(COMMAND ${REPOSE} ${R_ARGS} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT code MATCHES "^(${R_CODE})$")
    message(FATAL_ERROR "repose ${R_ARGS}: expected exit code ${R_CODE}, got ${code}:\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected '${regex}' in:\n${text}")
  endif()
endfunction()

# --quiet: the result's three lines on stdout, nothing on stderr (no header, no progress).
repose_run(CODE 0 ARGS aor ${tiny} --out ${dir}/single --quiet)
string(REGEX MATCHALL "\n" lines "${out}")
list(LENGTH lines count)
if(NOT count EQUAL 3 OR NOT err STREQUAL "")
  message(FATAL_ERROR "--quiet printed ${count} lines on stdout (expected 3) and on stderr:\n${err}")
endif()
file(READ ${dir}/single/result.csv first_result)

# Another configuration into the same directory: refused, the result untouched.
repose_run(CODE 2 ARGS aor ${tiny} --set material.friction=0.3 --out ${dir}/single --quiet)
expect_match("${err}" "holds the results of another configuration \\(material.friction = 0.3 now, 0.5 there\\); use another --out, or --force"
             "another configuration")
file(READ ${dir}/single/result.csv after_refusal)
if(NOT after_refusal STREQUAL first_result)
  message(FATAL_ERROR "a refused run changed result.csv")
endif()
# Another seed is another configuration too.
repose_run(CODE 2 ARGS aor ${tiny} --seed 2 --out ${dir}/single --quiet)
expect_match("${err}" "solver.seed = 2 now, 1 there" "another seed")
# The same configuration again is written (a rerun); --force replaces another's.
repose_run(CODE 0 ARGS aor ${tiny} --out ${dir}/single --quiet)
repose_run(CODE 0 ARGS aor ${tiny} --set material.friction=0.3 --out ${dir}/single --quiet --force)
expect_match("${err}" "warning: --force: .* replacing them" "--force")
file(READ ${dir}/single/config.toml forced)
expect_match("${forced}" "\nfriction = 0.3 " "--force wrote the new configuration")

# A study's directory: never written, even with --force.
file(MAKE_DIRECTORY ${dir}/study)
file(WRITE ${dir}/study/fingerprint.txt "# another study\nfingerprint = 0\n")
repose_run(CODE 2 ARGS aor ${tiny} --out ${dir}/study --force --quiet)
expect_match("${err}" "is a study's or calibration's results directory \\(it holds fingerprint.txt\\)"
             "a study's directory")
if(EXISTS ${dir}/study/result.csv OR EXISTS ${dir}/study/config.toml)
  message(FATAL_ERROR "repose aor wrote into a study's directory")
endif()

# repose run --dry-run into that directory warns as the real run refuses, and writes nothing.
repose_run(CODE 0 ARGS run ${SOURCE}/tests/data/tiny_study.toml --dry-run --out ${dir}/study)
expect_match("${err}" "warning: .*study holds the results of a different design or configuration.*\\(repose run would refuse it\\)"
             "--dry-run into another study's directory")
if(EXISTS ${dir}/study/runs)
  message(FATAL_ERROR "--dry-run wrote into the directory")
endif()
repose_run(CODE 2 ARGS run ${SOURCE}/tests/data/tiny_study.toml --out ${dir}/study --quiet)
expect_match("${err}" "holds the results of a different design" "the real run refuses")

# Plausibility: a lift speed meant in mm/s warns, before the run's header (the run goes on: its
# heap may or may not be measurable).
repose_run(CODE "0|1" ARGS aor ${tiny} --set test.lift_speed=50 --set solver.rest_time_limit=0.02
           --out ${dir}/fast_lift)
expect_match("${err}" "warning: --set test.lift_speed: test.lift_speed = 50 m/s is faster than free fall"
             "the lift speed warning")
string(FIND "${err}" "test.lift_speed = 50 m/s" warning_at)
string(FIND "${err}" "mass model:" header_at)
if(header_at LESS warning_at)
  message(FATAL_ERROR "the warning came after the run's header:\n${err}")
endif()

# A study's runs are checked too, each warning once with the runs it concerns.
file(WRITE ${dir}/fast_study.toml "[study]\nname = \"fast\"\nbase = \"${tiny}\"\narray = \"L4(2^3)\"\n"
     "[[factor]]\nname = \"V\"\nlabel = \"Lift speed\"\nlevels = [\n"
     "  { label = \"0.05\", set = { \"test.lift_speed\" = 0.05 } },\n"
     "  { label = \"50\", set = { \"test.lift_speed\" = 50.0 } },\n]\n")
repose_run(CODE 0 ARGS run ${dir}/fast_study.toml --dry-run)
expect_match("${err}" "warning \\(runs 3, 4\\): [^\n]*factor V: test.lift_speed = 50 m/s is faster than free fall"
             "a study's plausibility warnings")

# psd.min meant in um: blamed, with the values in metres.
repose_run(CODE 2 ARGS aor ${tiny} --set psd.min=20 --out ${dir}/um)
expect_match("${err}" "--set psd.min: psd.min = 20 m must be smaller than psd.max = 0.0006 m; lengths are in metres"
             "psd.min in um")

# The direct stiffness form runs, and its config.toml reads back as the same configuration.
file(READ ${tiny} tiny_text)
string(REPLACE "effective_modulus = 1.0e5" "normal_stiffness = 1.0e5\nshear_stiffness = 6.0e4"
               direct_text "${tiny_text}")
file(WRITE ${dir}/direct.toml "${direct_text}")
repose_run(CODE 0 ARGS aor ${dir}/direct.toml --out ${dir}/direct --quiet)
file(READ ${dir}/direct/config.toml direct_config)
expect_match("${direct_config}" "\nnormal_stiffness = 100000.0 " "the direct form in config.toml")
if(direct_config MATCHES "effective_modulus")
  message(FATAL_ERROR "config.toml of the direct form writes the modulus keys:\n${direct_config}")
endif()
repose_run(CODE 0 ARGS aor ${dir}/direct.toml --out ${dir}/direct --quiet)

# Options.
repose_run(CODE 2 ARGS aor ${tiny} --seed -1 --out ${dir}/seed)
expect_match("${err}" "--seed must be a non-negative integer, got -1" "--seed -1")
if(err MATCHES "--set")
  message(FATAL_ERROR "--seed -1 blames --set: ${err}")
endif()
repose_run(CODE 2 ARGS run ${SOURCE}/tests/data/tiny_study.toml --replicates 0 --dry-run)
expect_match("${err}" "--replicates: must be at least 1, got 0" "--replicates 0")
string(LENGTH "${err}" length)
if(length GREATER 200)
  message(FATAL_ERROR "--replicates 0: a ${length}-character message:\n${err}")
endif()
file(WRITE ${dir}/responses.csv "run,r1,r2\n1,30,31\n2,32,33\n3,29,30\n4,34,35\n")
repose_run(CODE 2 ARGS analyze ${SOURCE}/tests/data/tiny_study.toml --responses ${dir}/responses.csv
           --pool mu,mu_r --out ${dir}/analysis)
expect_match("${err}" "--pool names every factor of tiny" "--pool of every factor")
repose_run(CODE 0 ARGS run --help)
expect_match("${out}" "default 0: all cores" "--jobs 0 in --help")

# repose aor --dry-run prints the run's estimate and writes nothing; in 3D the sphere count and the
# 3D rate. The tests of space refuse the commands that are 2D only, naming test.dimensions.
repose_run(CODE 0 ARGS aor ${SOURCE}/designs/quick3d.toml --dry-run --out ${dir}/dry3d)
expect_match("${out}" "test.dimensions = 3" "aor --dry-run")
expect_match("${out}" "particles: [0-9]+ in the fill" "aor --dry-run")
expect_match("${out}" "8.2e\\+06 particle-steps/s" "aor --dry-run in 3D")
if(EXISTS ${dir}/dry3d)
  message(FATAL_ERROR "repose aor --dry-run wrote ${dir}/dry3d")
endif()
repose_run(CODE 2 ARGS shear ${SOURCE}/designs/quick3d.toml --out ${dir}/shear3d --quiet)
expect_match("${err}" "quick3d.toml:[0-9]+: test.dimensions = 3: the shear test runs in 2D only"
             "shear in 3D")
# The LAMMPS deck of a 3D test: spheres, the round plate, the lifting tube, the rolling dashpot as
# SDS's gamma_roll (an approximation it names), and the command that measures its dump.
repose_run(CODE 0 ARGS export lammps ${SOURCE}/designs/quick3d.toml --out ${dir}/export3d)
expect_match("${out}" "[0-9]+ spheres, seed 1" "export lammps in 3D")
expect_match("${err}" "warning: material.rolling_damping: " "export lammps in 3D")
file(READ ${dir}/export3d/in.aor deck3d)
expect_match("${deck3d}" "dimension 3" "the 3D deck")
expect_match("${deck3d}" "region cylinder cylinder z 0 0 0.006 0 [0-9.e-]+ side in open 1 open 2"
             "the 3D deck's tube")
expect_match("${deck3d}" "rolling sds [0-9.e-]+ [0-9.e-]+ 0.5 damping" "the 3D deck's rolling")
expect_match("${deck3d}" "final.dump id x y z radius" "the 3D deck's dump")

# A shear study or a joint calibration on a 3D base is refused when its file loads, not job by job.
file(READ ${SOURCE}/designs/quick_joint_calibration_base.toml base_text)
string(REPLACE "[test]\n" "[test]\ndimensions = 3\nfill = \"porosity\"\nporosity = 0.4\n" base_text
       "${base_text}")
string(REPLACE "mass_model = \"disk\"" "mass_model = \"sphere\"" base_text "${base_text}")
file(WRITE ${dir}/base3d.toml "${base_text}")
file(WRITE ${dir}/shear3d_study.toml "[study]\nname = \"s3\"\nbase = \"base3d.toml\"\n"
     "test = \"shear\"\narray = \"L4(2^3)\"\n\n[[factor]]\nname = \"A\"\ncolumn = 1\nlevels = [\n"
     "  { label = \"0.3\", set = { \"material.friction\" = 0.3 } },\n"
     "  { label = \"0.5\", set = { \"material.friction\" = 0.5 } },\n]\n")
repose_run(CODE 2 ARGS run ${dir}/shear3d_study.toml --dry-run)
expect_match("${err}" "base3d.toml:[0-9]+: test.dimensions = 3: the shear test runs in 2D only"
             "a shear study in 3D")
file(READ ${SOURCE}/designs/quick_joint_calibration.toml joint_text)
string(REPLACE "quick_joint_calibration_base.toml" "base3d.toml" joint_text "${joint_text}")
file(WRITE ${dir}/joint3d.toml "${joint_text}")
repose_run(CODE 2 ARGS calibrate ${dir}/joint3d.toml --dry-run)
expect_match("${err}" "joint3d.toml: a shear target needs a 2D base" "a joint calibration in 3D")
