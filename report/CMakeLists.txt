# How results are written: report.json objects, CSV tables, SVG plots, text and Markdown tables.
# Above the porosity layer (which returns plain data) and below the command line.
file(GLOB PACKBED_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packbed_report ${PACKBED_REPORT_SOURCES})
add_library(packbed::report ALIAS packbed_report)
target_link_libraries(packbed_report PUBLIC packbed::porosity nlohmann_json::nlohmann_json PRIVATE packbed_warnings)
