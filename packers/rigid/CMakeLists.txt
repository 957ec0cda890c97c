file(GLOB PACKBED_RIGID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_rigid ${PACKBED_RIGID_SOURCES})
add_library(packbed::rigid ALIAS packbed_rigid)
target_link_libraries(packbed_rigid PUBLIC packbed::geometry PRIVATE packbed::pour OpenMP::OpenMP_CXX packbed_warnings)
