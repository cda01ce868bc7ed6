add_executable(heptaplan_bench bench_plan.cpp bench_report.cpp)
target_link_libraries(heptaplan_bench PRIVATE heptaplan benchmark::benchmark)
target_compile_definitions(heptaplan_bench PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
