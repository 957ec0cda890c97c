file(GLOB PACKBED_DROP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_drop ${PACKBED_DROP_SOURCES})
add_library(packbed::drop ALIAS packbed_drop)
target_link_libraries(packbed_drop PUBLIC packbed::geometry PRIVATE Boost::headers packbed_warnings)
