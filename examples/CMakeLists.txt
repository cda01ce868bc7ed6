# Each example links only the floors it uses: the first reads a scene and draws the report,
# the second plans with the core alone.
add_executable(01_plan_a_scene 01_plan_a_scene.cpp)
target_link_libraries(01_plan_a_scene PRIVATE heptaplan::report)
add_executable(02_problem_in_code 02_problem_in_code.cpp)
target_link_libraries(02_problem_in_code PRIVATE heptaplan::core)

if(HEPTAPLAN_BUILD_TESTS)
  add_test(NAME example_01_plan_a_scene COMMAND 01_plan_a_scene ${PROJECT_SOURCE_DIR}/examples/paper_case_1.yaml
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME example_02_problem_in_code COMMAND 02_problem_in_code WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
