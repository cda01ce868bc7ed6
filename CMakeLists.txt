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

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# PNG figures, confined to src/report/png.cpp (fontconfig only to hand cairo's fonts back at exit)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo fontconfig)
find_package(Pagmo REQUIRED)   # the path search's optimizers (src/core/path/evolutionary_search.cpp only)
find_package(TBB REQUIRED)     # parallel lanes of the path search; --threads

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

add_library(heptaplan
  src/core/math/polynomial.cpp
  src/core/model/geometry.cpp
  src/core/model/world.cpp
  src/core/model/kinematics.cpp
  src/core/model/dynamics.cpp
  src/core/model/joint_path.cpp
  src/core/path/genetic_algorithm.cpp
  src/core/path/feasibility.cpp
  src/core/path/evolutionary_search.cpp
  src/core/path/path_search.cpp
  src/core/timing/time_scaling.cpp
  src/core/certify/certificate.cpp
  src/core/certify/torque_certificate.cpp
  src/core/certify/verify.cpp
  src/core/timing/trajectory.cpp
  src/core/timing/motion_peaks.cpp
  src/core/options.cpp
  src/core/result.cpp
  src/core/plan.cpp
  src/core/study.cpp
  src/io/scene.cpp
  src/io/atomic_file.cpp
  src/io/result_json.cpp
  src/io/trajectory_csv.cpp
  src/io/write_outputs.cpp
  src/report/figure.cpp
  src/report/svg.cpp
  src/report/png.cpp
  src/report/plot.cpp
  src/report/figure_motion.cpp
  src/report/figure_joints.cpp
  src/report/figure_search.cpp
  src/report/figure_study.cpp
  src/report/report.cpp
  src/report/report_html.cpp
)
add_library(heptaplan::heptaplan ALIAS heptaplan)
target_include_directories(heptaplan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heptaplan
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json Pagmo::pagmo TBB::tbb PkgConfig::CAIRO)
target_compile_options(heptaplan PRIVATE -Wall -Wextra -Wpedantic)

add_executable(heptaplan_cli app/main.cpp app/study_file.cpp)
set_target_properties(heptaplan_cli PROPERTIES OUTPUT_NAME heptaplan)
target_link_libraries(heptaplan_cli PRIVATE heptaplan CLI11::CLI11 TBB::tbb)
target_compile_options(heptaplan_cli PRIVATE -Wall -Wextra -Wpedantic)

# `cmake --install build` puts the library, headers, CLI and a package config in place, so
# another project can use find_package(heptaplan) and link heptaplan::heptaplan.
include(CMakePackageConfigHelpers)
install(TARGETS heptaplan EXPORT heptaplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS heptaplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/heptaplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT heptaplanTargets NAMESPACE heptaplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/heptaplan)
configure_package_config_file(cmake/heptaplanConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/heptaplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/heptaplanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/heptaplan)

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
