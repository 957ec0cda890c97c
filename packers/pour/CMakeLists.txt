# What the two pouring packers (dem, rigid) share: where and when spheres enter the container.
file(GLOB PACKBED_POUR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_pour ${PACKBED_POUR_SOURCES})
add_library(packbed::pour ALIAS packbed_pour)
target_link_libraries(packbed_pour PUBLIC packbed::geometry PRIVATE packbed_warnings)
