# The OMPL baseline (issue 4, item 7): heptaplan against OMPL's RRTConnect + path simplifier,
# time-parameterised two ways, and OMPL benchmark .log output. Built only when OMPL is found;
# OMPL's and boost's headers stay in ompl_baseline.cpp.
find_package(ompl QUIET)
if(NOT OMPL_FOUND)
  message(STATUS "OMPL not found: the OMPL baseline (bench/ompl) is not built")
  return()
endif()
find_package(yaml-cpp REQUIRED)
# Debian's omplConfig.cmake also lists libboost_filesystem.so and friends, which libompl-dev
# does not install; libompl.so already links them, and nothing here calls boost directly.
find_library(HEPTAPLAN_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)

add_library(heptaplan_ompl_baseline STATIC retime.cpp benchmark_log.cpp ompl_baseline.cpp)
target_include_directories(heptaplan_ompl_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(heptaplan_ompl_baseline SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(heptaplan_ompl_baseline PUBLIC heptaplan::io heptaplan_internal_headers PRIVATE ${HEPTAPLAN_OMPL_LIBRARY})
target_compile_definitions(heptaplan_ompl_baseline PRIVATE HEPTAPLAN_OMPL_VERSION="${OMPL_VERSION}")

add_executable(heptaplan_vs_ompl vs_ompl.cpp)
target_link_libraries(heptaplan_vs_ompl PRIVATE heptaplan_ompl_baseline yaml-cpp CLI11::CLI11)
target_compile_definitions(heptaplan_vs_ompl PRIVATE
  HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HEPTAPLAN_VERSION="${PROJECT_VERSION}")
set_target_properties(heptaplan_vs_ompl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# --threads: heptaplan's path search may run on TBB; cap it like the CLI's --threads does.
find_package(TBB QUIET)
if(TBB_FOUND)
  target_link_libraries(heptaplan_vs_ompl PRIVATE TBB::tbb)
  target_compile_definitions(heptaplan_vs_ompl PRIVATE HEPTAPLAN_HAVE_TBB)
endif()

if(NOT HEPTAPLAN_BUILD_TESTS)
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(name test_retime test_benchmark_log test_ompl_baseline)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE heptaplan_ompl_baseline GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 30)
endforeach()

add_test(NAME vs_ompl_markdown_keeps_hand_text
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/markdown -DVS=$<TARGET_FILE:heptaplan_vs_ompl>
    -DSCENE=${PROJECT_SOURCE_DIR}/examples/free_space.yaml -P ${CMAKE_CURRENT_SOURCE_DIR}/check_markdown.cmake)
set_tests_properties(vs_ompl_markdown_keeps_hand_text PROPERTIES TIMEOUT 120)

# End to end: the comparison program writes .log files for two seeds of free_space, and OMPL's
# own ompl_benchmark_statistics (Debian: ompl-demos, not installed by default: it pulls in
# matplotlib and scipy) loads them into a database with every run. Point
# HEPTAPLAN_OMPL_BENCHMARK_STATISTICS at the script to run it.
find_program(HEPTAPLAN_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
find_program(HEPTAPLAN_PYTHON3 python3)
if(HEPTAPLAN_OMPL_BENCHMARK_STATISTICS AND HEPTAPLAN_PYTHON3)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/statistics)
  add_test(NAME ompl_benchmark_statistics_reads_our_logs
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DVS=$<TARGET_FILE:heptaplan_vs_ompl>
      -DSTATS=${HEPTAPLAN_OMPL_BENCHMARK_STATISTICS} -DPYTHON=${HEPTAPLAN_PYTHON3}
      -DSCENE=${PROJECT_SOURCE_DIR}/examples/free_space.yaml
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_statistics.cmake)
  set_tests_properties(ompl_benchmark_statistics_reads_our_logs PROPERTIES TIMEOUT 120)
else()
  message(STATUS "ompl_benchmark_statistics not found: the .log round trip through it is not tested")
endif()
