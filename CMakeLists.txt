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

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(porosity)
add_subdirectory(packers/drop)
add_subdirectory(packers/dem)
add_subdirectory(app)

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
