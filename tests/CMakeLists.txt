find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, so a failing file is easy to find and files build in parallel.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)  # private headers
  target_link_libraries(${name} PRIVATE heptaplan GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json yaml-cpp)
  target_compile_definitions(${name} PRIVATE
    HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEPTAPLAN_CLI="$<TARGET_FILE:heptaplan_cli>")
  add_dependencies(${name} heptaplan_cli)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 30)
endforeach()
