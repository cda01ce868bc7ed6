# heptaplan::io: scene files in, result.json and trajectory.csv out. yaml-cpp and nlohmann_json
# stay in its sources.
heptaplan_component(io
  SOURCES
    scene.cpp
    atomic_file.cpp
    result_json.cpp
    obstruction_json.cpp
    trajectory_csv.cpp
    write_outputs.cpp)
target_link_libraries(heptaplan_io PUBLIC heptaplan_core PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/heptaplan/io DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heptaplan)
