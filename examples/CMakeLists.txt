foreach(example 01_plan_a_scene 02_problem_in_code)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE heptaplan::heptaplan)
endforeach()

if(HEPTAPLAN_BUILD_TESTS)
  add_test(NAME example_01_plan_a_scene COMMAND 01_plan_a_scene ${PROJECT_SOURCE_DIR}/examples/paper_case_1.yaml)
  add_test(NAME example_02_problem_in_code COMMAND 02_problem_in_code WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
