add_executable(heptaplan_bench bench_plan.cpp bench_report.cpp)
target_link_libraries(heptaplan_bench PRIVATE heptaplan::report heptaplan_internal_headers benchmark::benchmark)
target_compile_definitions(heptaplan_bench PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The side-by-side comparison of every mode on every bundled scene (docs/benchmarks.md).
add_executable(heptaplan_compare compare.cpp)
target_link_libraries(heptaplan_compare PRIVATE heptaplan::io heptaplan_internal_headers TBB::tbb)
target_compile_definitions(heptaplan_compare PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Benchmark scenes nobody chose to suit heptaplan (issue 10 item 4): random, OMPL's demo
# problems at N links, free space at N links, many circles. heptaplan_scenes writes them.
add_library(heptaplan_scene_generator STATIC scene_generator.cpp scene_yaml.cpp)
target_include_directories(heptaplan_scene_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heptaplan_scene_generator PUBLIC heptaplan::core heptaplan_internal_headers)
add_executable(heptaplan_scenes scenes_main.cpp)
target_link_libraries(heptaplan_scenes PRIVATE heptaplan_scene_generator heptaplan::io CLI11::CLI11)
if(HEPTAPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_scene_generator test_scene_generator.cpp)
  target_link_libraries(test_scene_generator PRIVATE heptaplan_scene_generator heptaplan::io GTest::gtest GTest::gtest_main)
  gtest_discover_tests(test_scene_generator DISCOVERY_TIMEOUT 30)
endif()
# The structured path search against sade: bundled, free-space and random scenes (issue 10).
add_executable(heptaplan_structured structured.cpp)
target_link_libraries(heptaplan_structured PRIVATE heptaplan::io heptaplan_internal_headers TBB::tbb)
target_compile_definitions(heptaplan_structured PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The waypoint search by OMPL's RRTConnect in the module heptaplan_ompl: median time per scene.
add_executable(heptaplan_waypoints waypoints.cpp)
target_link_libraries(heptaplan_waypoints PRIVATE heptaplan::io heptaplan_internal_headers)
target_compile_definitions(heptaplan_waypoints PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
