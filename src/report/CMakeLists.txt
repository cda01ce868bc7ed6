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
    report.cpp
    report_html.cpp
  INTERNAL_HEADERS
    report/figure.hpp)  # report.hpp's functions return a Figure
target_link_libraries(heptaplan_report PUBLIC heptaplan_core heptaplan_io
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/heptaplan/report DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heptaplan)
