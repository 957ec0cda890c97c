# The command line: every command and its helpers in a library the tests link too, and a main().
file(GLOB PACKBED_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PACKBED_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(packbed_cli STATIC ${PACKBED_APP_SOURCES})
# Every file that includes CLI11 in one unity group, so that its header (about 5 s to compile, most of
# it the validator objects it defines) is compiled once; the rest in another.
foreach(source ${PACKBED_APP_SOURCES})
  file(STRINGS ${source} uses_cli11 REGEX "#include (<CLI/CLI.hpp>|\"app/(commands|scene_options).hpp\")")
  if(uses_cli11)
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP commands)
  else()
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP runs)
  endif()
endforeach()
set_target_properties(packbed_cli PROPERTIES UNITY_BUILD_MODE GROUP)
# The command layer parses arguments and writes tables in milliseconds; the numerics live in the
# libraries. At -O1 it compiles in two thirds of the -O3 time (26 s -> 17 s for the commands group,
# measured alone), which the user waits for before the first run.
target_compile_options(packbed_cli PRIVATE $<$<CONFIG:Release>:-O1>)
target_link_libraries(packbed_cli PUBLIC packbed::core packbed::geometry packbed::porosity packbed::report
  packbed::drop packbed::dem packbed::rigid packbed::resolve CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE OpenMP::OpenMP_CXX packbed_warnings)

add_executable(packbed main.cpp)
target_link_libraries(packbed PRIVATE packbed_cli packbed_warnings)
# build/packbed, where the README says it is.
set_target_properties(packbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
