file(GLOB PACKBED_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(packbed ${PACKBED_APP_SOURCES})
target_link_libraries(packbed PRIVATE packbed::core packbed::geometry packbed::porosity
  packbed::drop packbed::dem CLI11::CLI11 nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX packbed_warnings)
# build/packbed, where the README says it is.
set_target_properties(packbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
