cmake_minimum_required(VERSION 3.18)
project(packbed VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PACKBED_BUILD_TESTS "Build the Catch2 test suites" ON)
option(PACKBED_BUILD_BENCH "Build the benchmarks in bench/" ON)
# A fresh build spends most of its time parsing the same heavy headers (CLI11, nlohmann-json, Eigen,
# CGAL) once per source file; unity builds compile each library as a few merged translation units,
# which halves the time of the quick start. OFF gives faster rebuilds while editing one file.
option(PACKBED_UNITY_BUILD "Compile the libraries and the binary as unity translation units" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Boost 1.70 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CGAL REQUIRED)

# Warnings as an INTERFACE target: every packbed target links it, consumers do not inherit it.
add_library(packbed_warnings INTERFACE)
target_compile_options(packbed_warnings INTERFACE -Wall -Wextra -Wpedantic)

set(CMAKE_UNITY_BUILD ${PACKBED_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(porosity)
add_subdirectory(packers/pour)
add_subdirectory(report)
add_subdirectory(packers/drop)
add_subdirectory(packers/dem)
add_subdirectory(packers/rigid)
add_subdirectory(packers/resolve)
add_subdirectory(app)
set(CMAKE_UNITY_BUILD OFF)  # the test suites and benchmarks: one object per file

if(PACKBED_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  # CGAL's config (found above) declares BUILD_TESTING OFF, which makes include(CTest) skip this.
  enable_testing()
  include(Catch)
  add_subdirectory(tests)
endif()
if(PACKBED_BUILD_BENCH)
  add_subdirectory(bench)
endif()
