file(GLOB PACKBED_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_dem ${PACKBED_DEM_SOURCES})
add_library(packbed::dem ALIAS packbed_dem)
target_link_libraries(packbed_dem PUBLIC packbed::geometry PRIVATE packbed::pour OpenMP::OpenMP_CXX packbed_warnings)
