add_executable(heptaplan_bench bench_plan.cpp bench_report.cpp)
target_link_libraries(heptaplan_bench PRIVATE heptaplan::report heptaplan_internal_headers benchmark::benchmark)
target_compile_definitions(heptaplan_bench PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The side-by-side comparison of every mode on every bundled scene (docs/benchmarks.md).
add_executable(heptaplan_compare compare.cpp)
target_link_libraries(heptaplan_compare PRIVATE heptaplan::io heptaplan_internal_headers TBB::tbb)
target_compile_definitions(heptaplan_compare PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The structured path search against sade: bundled, free-space and random scenes (issue 10).
add_executable(heptaplan_structured structured.cpp)
target_link_libraries(heptaplan_structured PRIVATE heptaplan::io heptaplan_internal_headers TBB::tbb)
target_compile_definitions(heptaplan_structured PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
