file(GLOB PACKBED_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_core ${PACKBED_CORE_SOURCES})
add_library(packbed::core ALIAS packbed_core)
target_include_directories(packbed_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(packbed_core PUBLIC PACKBED_VERSION="${PROJECT_VERSION}"
  PACKBED_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(packbed_core PUBLIC Eigen3::Eigen
  nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus packbed_warnings)
