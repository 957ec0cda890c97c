# resolve(): the one entry to a resolved scene, above geometry and the packers whose plans it runs.
file(GLOB PACKBED_RESOLVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_resolve ${PACKBED_RESOLVE_SOURCES})
add_library(packbed::resolve ALIAS packbed_resolve)
target_link_libraries(packbed_resolve PUBLIC packbed::geometry
  PRIVATE packbed::dem packbed::drop packbed::rigid packbed::pour packbed_warnings)
