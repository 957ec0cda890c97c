# The command line: every command and its helpers in a library the tests link too, and a main().
file(GLOB PACKBED_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PACKBED_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(packbed_cli STATIC ${PACKBED_APP_SOURCES})
target_link_libraries(packbed_cli PUBLIC packbed::core packbed::geometry packbed::porosity packbed::report
  packbed::drop packbed::dem packbed::rigid CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE OpenMP::OpenMP_CXX packbed_warnings)

add_executable(packbed main.cpp)
target_link_libraries(packbed PRIVATE packbed_cli packbed_warnings)
# build/packbed, where the README says it is.
set_target_properties(packbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
