file(GLOB PACKBED_POROSITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_porosity ${PACKBED_POROSITY_SOURCES})
add_library(packbed::porosity ALIAS packbed_porosity)
target_link_libraries(packbed_porosity PUBLIC packbed::geometry
  PRIVATE OpenMP::OpenMP_CXX CGAL::CGAL packbed_warnings)
