cmake_minimum_required(VERSION 3.20)
project(heptaplan VERSION 0.1.0 DESCRIPTION "Smooth, certified point-to-point motion planning for planar arms" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HEPTAPLAN_BUILD_TESTS "Build the test suite" ON)
option(HEPTAPLAN_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
# Reliability builds, each in a directory of its own (`make sanitize`, `make fuzz`; docs/reliability.md).
option(HEPTAPLAN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEPTAPLAN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang++ only; implies the sanitizers)" OFF)
if(HEPTAPLAN_SANITIZE OR HEPTAPLAN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Eigen assumes glibc's malloc is not 16-byte aligned under ASan and switches to its own
  # aligned allocator; libpagmo.so (built without ASan) frees what our inlined pagmo code
  # allocates and vice versa, so both must agree: glibc's and ASan's malloc are 16-aligned.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(HEPTAPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for every target here and below: libraries, CLI, tests, bench, examples, fuzzers.
add_compile_options(-Wall -Wextra -Wpedantic)
# The libraries are position-independent when the Python module links them, and GCC then
# assumes any exported function may be interposed at load time, so it stops inlining one into
# another (JointPath::value into JointPath::evaluate, ...). Nothing here is meant to be
# interposed. Clang assumes as much already.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# PNG figures: the module heptaplan_png (src/report/CMakeLists.txt; fontconfig only to hand cairo's
# fonts back at exit)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo fontconfig)
find_package(Pagmo REQUIRED)   # the path search's optimizers: the module heptaplan_pagmo (src/core/CMakeLists.txt)
find_package(TBB REQUIRED)     # parallel lanes of the path search; --threads
find_package(NLopt REQUIRED)   # local solvers on exact gradients: the structured path search, objective: time
# Boost.Geometry's R-tree (header-only, src/core/model/world_index.cpp only): the broad phase that
# lets the arm-versus-world queries look at the obstacles near the arm, not at all of them.
find_package(Boost 1.71 REQUIRED)

# Python bindings (python/, docs/python.md) for Debian's interpreter, whatever python3 is first on
# PATH: on by default when pybind11 and that interpreter are found. Not with the sanitizers or the
# fuzzer, whose runtimes a plain python3 cannot load.
set(HEPTAPLAN_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the bindings are built for")
set(heptaplan_python_default OFF)
if(EXISTS ${HEPTAPLAN_PYTHON_EXECUTABLE} AND NOT HEPTAPLAN_SANITIZE AND NOT HEPTAPLAN_FUZZ)
  set(Python_EXECUTABLE ${HEPTAPLAN_PYTHON_EXECUTABLE})
  set(PYTHON_EXECUTABLE ${HEPTAPLAN_PYTHON_EXECUTABLE})
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set(heptaplan_python_default ON)
  endif()
endif()
option(HEPTAPLAN_BUILD_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)" ${heptaplan_python_default})

# Three libraries, one a folder: core (the method), io (files), report (figures and
# report.html), each building on the ones before it. Static, as before the split: nothing to
# find at run time and no PIC or interposition cost in the search's hot loops. The price: a
# static library's private dependencies (TBB, NLopt, yaml-cpp...) are link dependencies
# of its users, so the installed config finds them, for the components asked for only
# (cmake/heptaplanConfig.cmake.in).
set(HEPTAPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/heptaplan)
# The module heptaplan_pagmo, loaded at run time (src/core/CMakeLists.txt), in lib/heptaplan of
# the build tree as of the install.
set(HEPTAPLAN_PAGMO_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/heptaplan)
set(HEPTAPLAN_PAGMO_BUILD_DIR ${CMAKE_BINARY_DIR}/${HEPTAPLAN_PAGMO_INSTALL_DIR})
include(cmake/heptaplan_component.cmake)
add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/report)
# heptaplan::heptaplan: all three, as one name (report brings io and core).
add_library(heptaplan INTERFACE)
target_link_libraries(heptaplan INTERFACE heptaplan_report)
add_library(heptaplan::heptaplan ALIAS heptaplan)
install(TARGETS heptaplan EXPORT heptaplan-report-targets)

# The internal headers (src/), for code that tests or measures the internals, and the CLI (its
# study.csv is written atomically as result.json is). Public headers never include them.
add_library(heptaplan_internal_headers INTERFACE)
target_include_directories(heptaplan_internal_headers INTERFACE ${PROJECT_SOURCE_DIR}/src)

add_executable(heptaplan_cli app/main.cpp app/study_file.cpp)
set_target_properties(heptaplan_cli PROPERTIES OUTPUT_NAME heptaplan)
target_link_libraries(heptaplan_cli PRIVATE heptaplan::report heptaplan_internal_headers CLI11::CLI11 TBB::tbb)

# `cmake --install build` puts the libraries, headers, CLI and a package config in place, so
# another project can use find_package(heptaplan [COMPONENTS core io report]) and link
# heptaplan::core, heptaplan::io, heptaplan::report or heptaplan::heptaplan (all three).
include(CMakePackageConfigHelpers)
install(TARGETS heptaplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
configure_package_config_file(cmake/heptaplanConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfig.cmake
  INSTALL_DESTINATION ${HEPTAPLAN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfigVersion.cmake
  DESTINATION ${HEPTAPLAN_CMAKE_DIR})

if(HEPTAPLAN_BUILD_TESTS)
  enable_testing()
endif()

option(HEPTAPLAN_BUILD_EXAMPLES "Build the example programs" ON)
if(HEPTAPLAN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(HEPTAPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HEPTAPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(HEPTAPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(HEPTAPLAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()
# heptaplan against OMPL (bench/ompl): built only when OMPL is found.
option(HEPTAPLAN_BUILD_OMPL_BASELINE "Build the OMPL comparison (needs libompl-dev)" ON)
if(HEPTAPLAN_BUILD_OMPL_BASELINE)
  add_subdirectory(bench/ompl)
endif()
