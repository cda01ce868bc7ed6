# heptaplan::report: the figures (SVG, and PNG through the module heptaplan_png) and report.html.
heptaplan_component(report
  SOURCES
    figure.cpp
    svg.cpp
    png_module.cpp
    plot.cpp
    figure_motion.cpp
    figure_joints.cpp
    figure_search.cpp
    figure_study.cpp
    placeholders.cpp
    report.cpp
    report_html.cpp)
target_link_libraries(heptaplan_report PUBLIC heptaplan_core heptaplan_io
  PRIVATE nlohmann_json::nlohmann_json)

# heptaplan_png: the PNG backend (png_boundary.hpp), a module loaded with dlopen on the first
# PNG, as heptaplan_pagmo is on the first pagmo search: cairo and the ~16 shared objects it
# brings cost nothing to a process that draws no PNG. It links cairo alone.
heptaplan_module(heptaplan_png png.cpp PkgConfig::CAIRO)
add_dependencies(heptaplan_report heptaplan_png)
set_source_files_properties(png_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "HEPTAPLAN_PNG_FILE=\"heptaplan_png${CMAKE_SHARED_MODULE_SUFFIX}\"")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/heptaplan/report DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heptaplan)

# report.html's template, style and script, edited as files and compiled in (assets.hpp).
set(assets assets/report.html assets/report.css assets/report.js)
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
add_custom_command(OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${assets_cpp} "-DINPUTS=$<JOIN:${assets},|>"
    -DNAMESPACE=heptaplan::report::assets -DHEADER=report/assets.hpp -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${assets} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} VERBATIM)
target_sources(heptaplan_report PRIVATE ${assets_cpp})
