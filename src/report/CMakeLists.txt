# heptaplan::report: the figures (SVG, and PNG through cairo in png.cpp) and report.html.
heptaplan_component(report
  SOURCES
    figure.cpp
    svg.cpp
    png.cpp
    plot.cpp
    figure_motion.cpp
    figure_joints.cpp
    figure_search.cpp
    figure_study.cpp
    placeholders.cpp
    report.cpp
    report_html.cpp)
target_link_libraries(heptaplan_report PUBLIC heptaplan_core heptaplan_io
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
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
