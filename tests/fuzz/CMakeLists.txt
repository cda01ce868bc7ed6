# libFuzzer targets (configure with CXX=clang++ -DHEPTAPLAN_FUZZ=ON; `make fuzz` does it all).
# The library is instrumented by the flags set in the top-level CMakeLists.txt.
foreach(name fuzz_scene fuzz_result)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE heptaplan::io heptaplan_internal_headers)
  target_compile_definitions(${name} PRIVATE HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
