# Repose: virtual angle-of-repose studies on a compact 2D DEM engine.
cmake_minimum_required(VERSION 3.22)
project(repose VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Link-time optimisation lets the contact law inline into the force loop.
include(CheckIPOSupported)
check_ipo_supported(RESULT repose_ipo_supported OUTPUT repose_ipo_output)
if(repose_ipo_supported)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()

option(REPOSE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(REPOSE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REPOSE_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(REPOSE_MPI "Build MPI execution of studies (mpirun -n N repose run DESIGN)" OFF)

add_library(repose_warnings INTERFACE)
target_compile_options(repose_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)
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
if(REPOSE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
