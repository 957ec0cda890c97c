file(GLOB PACKBED_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_geometry ${PACKBED_GEOMETRY_SOURCES})
add_library(packbed::geometry ALIAS packbed_geometry)
target_link_libraries(packbed_geometry PUBLIC packbed::core PRIVATE packbed_warnings)
