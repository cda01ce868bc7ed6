# A project that uses an installed heptaplan the way a user would, asking for the core alone
# (tests/cmake/consumer.cmake configures it with yaml-cpp, nlohmann_json and pkg-config hidden).
cmake_minimum_required(VERSION 3.20)
project(heptaplan_consumer LANGUAGES CXX)

find_package(heptaplan REQUIRED COMPONENTS core)
if(TARGET heptaplan::io OR TARGET heptaplan::report)
  message(FATAL_ERROR "find_package(heptaplan COMPONENTS core) loaded more than the core")
endif()
# A plain library name would link as -l<name> without being found, so look at the names too.
get_target_property(core_links heptaplan::core INTERFACE_LINK_LIBRARIES)
if(core_links MATCHES "yaml|nlohmann|PkgConfig|cairo|fontconfig")
  message(FATAL_ERROR "heptaplan::core links ${core_links}")
endif()

add_executable(plan_in_code plan_in_code.cpp)
target_link_libraries(plan_in_code PRIVATE heptaplan::core)
