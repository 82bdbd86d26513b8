# Repose: virtual angle-of-repose studies on a compact 2D DEM engine.
cmake_minimum_required(VERSION 3.22)
project(repose VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REPOSE_FUZZ "Build the fuzz targets as libFuzzer binaries (clang; ASan and UBSan on)" OFF)
set(REPOSE_SANITIZE "" CACHE STRING "Sanitizers: address,undefined or thread (CI stages)")
if(REPOSE_FUZZ)
  set(REPOSE_SANITIZE "address,undefined")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(REPOSE_SANITIZE)
  # Every report is an error (no recovery), frames kept for readable stacks.
  add_compile_options(-fsanitize=${REPOSE_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  # Also at the link: with LTO the code is generated there, and without it reports would recover.
  add_link_options(-fsanitize=${REPOSE_SANITIZE} -fno-sanitize-recover=all)
  if(REPOSE_SANITIZE MATCHES "address")
    # Use-after-scope instrumentation of the many small Eigen temporaries triples the engine's
    # time under ASan; heap, global and stack overflows are still caught.
    add_compile_options(-fno-sanitize-address-use-after-scope)
  endif()
endif()
# Off by default: the force loop and its contact law are one translation unit (engine/world.cpp),
# so link-time optimisation does not make the engine faster (peer_lift: the same time and state
# hash with and without it, 2026-12-17), and it makes every executable's link minutes long. The
# sanitizer builds turn it on (scripts/sanitize.sh), where it was measured to build faster.
option(REPOSE_LTO "Link-time optimisation of every target" OFF)
if(NOT REPOSE_FUZZ AND REPOSE_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT repose_ipo_supported OUTPUT repose_ipo_output)
  if(repose_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()

# Off by default: a portable x86-64 build moves the disks bit-identically on every machine, and
# uses the CPU's vector units anyway, chosen at run time (engine/vector_path.hpp). On, the
# compiler may use this CPU's instructions everywhere. The engine is compiled without fused
# multiply-adds either way (engine/CMakeLists.txt), so a world steps as in a portable build; the
# study layer (the generated fill, the measurement) may use them and round differently in the
# last bits, so runs differ from a portable build's by the run-to-run spread.
option(REPOSE_NATIVE "Build for this machine's CPU (-march=native)" OFF)
if(REPOSE_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native repose_has_march_native)
  if(NOT repose_has_march_native)
    message(FATAL_ERROR "REPOSE_NATIVE: the compiler does not accept -march=native")
  endif()
  add_compile_options(-march=native)
endif()

option(REPOSE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(REPOSE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REPOSE_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(REPOSE_MPI "Build MPI execution of studies (mpirun -n N repose run DESIGN)" OFF)

add_library(repose_warnings INTERFACE)
target_compile_options(repose_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 warns of overlapping copies inside std::string's operator+ (GCC bug 105329),
  # false positives in the library's own code.
  target_compile_options(repose_warnings INTERFACE -Wno-restrict)
endif()
if(REPOSE_WERROR)
  target_compile_options(repose_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(engine)
add_subdirectory(study)

if(REPOSE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
if(REPOSE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
