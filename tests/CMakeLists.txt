find_package(GTest REQUIRED)
include(GoogleTest)

# Under the sanitizers (make sanitize) the numeric cross-checks, each formula against an
# independent derivation (finite differences, dense sampling, brute force), are left out: the
# code they check runs under the sanitizers in every plan the other tests make, and they are
# among its slowest files to compile. The normal build runs them; -DHEPTAPLAN_SANITIZE_CROSS_CHECKS=ON
# keeps them.
option(HEPTAPLAN_SANITIZE_CROSS_CHECKS "Build the numeric cross-check tests in the sanitizer build too" OFF)
set(heptaplan_cross_checks test_dynamics test_gradients test_joint_path test_kinematics test_limit_constraints
    test_time_scaling test_torque_certificate test_trajectory)

# One executable per test file, so a failing file is easy to find and files build in parallel.
# The tests that run the CLI (HEPTAPLAN_CLI) need it built, as `cmake --build` (all) and
# `make test` do; it is not a dependency of each test target, which would hold every test's
# compilation back until the CLI is linked.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)

# What every test file is compiled and linked with, in one place, so that the precompiled
# header below is made with exactly the flags of the tests that reuse it.
add_library(heptaplan_test_settings INTERFACE)
# The tests' own code is neither measured nor shipped: at -Og it compiles in little more than
# half the time -O3 takes, and in three quarters of the sanitizer build's -O1 time
# (docs/reliability.md, "CI time"). The library under test keeps the build's flags.
target_compile_options(heptaplan_test_settings INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-Og>)
target_link_libraries(heptaplan_test_settings INTERFACE heptaplan::report heptaplan_internal_headers GTest::gtest nlohmann_json::nlohmann_json yaml-cpp TBB::tbb)
target_compile_definitions(heptaplan_test_settings INTERFACE
  HEPTAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEPTAPLAN_CLI="$<TARGET_FILE:heptaplan_cli>"
  $<$<BOOL:${HEPTAPLAN_SANITIZE}>:HEPTAPLAN_SANITIZED>)  # sweep.hpp

# The headers most test files include, parsed once into a precompiled header that every test
# reuses: a test file then compiles in 55-71% of the time (docs/reliability.md, "CI time").
# -DHEPTAPLAN_TEST_PCH=OFF compiles each file on its own, as a check that every one still
# includes what it uses.
option(HEPTAPLAN_TEST_PCH "Compile the tests with a shared precompiled header" ON)
if(HEPTAPLAN_TEST_PCH)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp CONTENT "// the precompiled header's own translation unit\n")
  add_library(heptaplan_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
  target_link_libraries(heptaplan_test_pch PRIVATE heptaplan_test_settings)
  target_precompile_headers(heptaplan_test_pch PRIVATE
    <gtest/gtest.h> <nlohmann/json.hpp>
    [["heptaplan/heptaplan.hpp"]] [["heptaplan/io/result.hpp"]] [["heptaplan/io/scene.hpp"]] [["heptaplan/verify.hpp"]]
    <algorithm> <cmath> <filesystem> <fstream> <numbers> <random> <sstream> <string> <vector>)
endif()

foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(HEPTAPLAN_SANITIZE AND NOT HEPTAPLAN_SANITIZE_CROSS_CHECKS AND name IN_LIST heptaplan_cross_checks)
    continue()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE heptaplan_test_settings GTest::gtest_main)
  if(HEPTAPLAN_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM heptaplan_test_pch)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 30)
endforeach()
target_link_libraries(test_figures PRIVATE PkgConfig::CAIRO)  # reads the PNGs back

# Independent check: plan each bundled scene with the CLI, then re-check the output with
# tools/check_result.py, a checker written from the contract alone (own dynamics, geometry and
# quadrature). Needs python3 with PyYAML; /usr/bin/python3 is preferred (Debian's python3-yaml).
find_program(HEPTAPLAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HEPTAPLAN_PYTHON python3)
set(heptaplan_have_yaml FALSE)
if(HEPTAPLAN_PYTHON)
  execute_process(COMMAND ${HEPTAPLAN_PYTHON} -c "import yaml"
    RESULT_VARIABLE heptaplan_yaml_rc OUTPUT_QUIET ERROR_QUIET)
  if(heptaplan_yaml_rc EQUAL 0)
    set(heptaplan_have_yaml TRUE)
  endif()
endif()
if(HEPTAPLAN_SANITIZE)
  # The checker is Python, which the sanitizers do not watch; the normal build runs these.
elseif(NOT heptaplan_have_yaml)
  message(STATUS "python3 with PyYAML not found: the independent result checks are not added")
else()
  # test_result_pieces runs the checker on piecewise results it writes.
  target_compile_definitions(test_result_pieces PRIVATE HEPTAPLAN_CHECKER_PYTHON="${HEPTAPLAN_PYTHON}")
  # Plan SCENE, then run the checker; with TAMPER, require it to reject a shortened duration.
  set(heptaplan_check_driver ${CMAKE_CURRENT_SOURCE_DIR}/cmake/independent_check.cmake)
  foreach(name paper_case_1 paper_case_3 free_space vertical_plane five_links tampered)
    set(scene ${name})
    set(tamper OFF)
    if(name STREQUAL "tampered")
      set(scene paper_case_1)
      set(tamper ON)
    endif()
    add_test(NAME independent_${name}
      COMMAND ${CMAKE_COMMAND}
        -DCLI=$<TARGET_FILE:heptaplan_cli> -DPYTHON=${HEPTAPLAN_PYTHON}
        -DCHECKER=${PROJECT_SOURCE_DIR}/tools/check_result.py
        -DSCENE=${PROJECT_SOURCE_DIR}/examples/${scene}.yaml
        -DOUT=${CMAKE_BINARY_DIR}/independent/${name} -DTAMPER=${tamper}
        -P ${heptaplan_check_driver})
    set_tests_properties(independent_${name} PROPERTIES TIMEOUT 600 LABELS independent)
  endforeach()
  # planner.min_clearance: the checker must find the margin kept.
  add_test(NAME independent_min_clearance
    COMMAND ${CMAKE_COMMAND}
      -DCLI=$<TARGET_FILE:heptaplan_cli> -DPYTHON=${HEPTAPLAN_PYTHON}
      -DCHECKER=${PROJECT_SOURCE_DIR}/tools/check_result.py
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/paper_case_3_margin.yaml
      -DOUT=${CMAKE_BINARY_DIR}/independent/min_clearance -DTAMPER=OFF
      -P ${heptaplan_check_driver})
  set_tests_properties(independent_min_clearance PROPERTIES TIMEOUT 600 LABELS independent)
endif()

# Figures and report.html of real runs, checked from the files alone by tools/check_figures.py
# (needs python3 only), and report.html played in headless Chromium when it is installed.
if(HEPTAPLAN_PYTHON)
  set(heptaplan_figures_driver ${CMAKE_CURRENT_SOURCE_DIR}/cmake/figures_check.cmake)
  set(scenes ${PROJECT_SOURCE_DIR}/examples)
  foreach(spec "paper_case_1|plan ${scenes}/paper_case_1.yaml"
               "no_path|plan ${PROJECT_SOURCE_DIR}/tests/scenes/blocked.yaml"
               "five_links|plan ${scenes}/five_links.yaml"
               "vertical_plane|plan ${scenes}/vertical_plane.yaml"
               "study|study ${scenes}/paper_case_1.yaml --runs 3 --seed 6")
    string(REPLACE "|" ";" parts "${spec}")
    list(GET parts 0 name)
    list(GET parts 1 args)
    set(check_args "")
    set(checker ${PROJECT_SOURCE_DIR}/tools/check_figures.py)
    if(name STREQUAL "study")
      set(check_args "--study")
    endif()
    add_test(NAME figures_${name}
      COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:heptaplan_cli> -DPYTHON=${HEPTAPLAN_PYTHON} -DARGS=${args}
        -DCHECKER=${checker} -DCHECK_ARGS=${check_args} -DOUT=${CMAKE_BINARY_DIR}/figures/${name}
        -P ${heptaplan_figures_driver})
    set_tests_properties(figures_${name} PROPERTIES TIMEOUT 120 LABELS figures FIXTURES_SETUP figures_${name})
  endforeach()

  find_program(HEPTAPLAN_CHROMIUM NAMES chromium chromium-browser)
  if(HEPTAPLAN_SANITIZE)
    # The browser runs report.js, not heptaplan's code: nothing for the sanitizers to watch.
  elseif(HEPTAPLAN_CHROMIUM)
    foreach(name paper_case_1 no_path)
      add_test(NAME browser_report_${name}
        COMMAND ${HEPTAPLAN_PYTHON} ${PROJECT_SOURCE_DIR}/tools/check_report_browser.py ${HEPTAPLAN_CHROMIUM}
          ${CMAKE_BINARY_DIR}/figures/${name}/report.html --screenshot ${CMAKE_BINARY_DIR}/figures/${name}/report.png)
      set_tests_properties(browser_report_${name} PROPERTIES TIMEOUT 120 LABELS browser FIXTURES_REQUIRED figures_${name})
    endforeach()
  else()
    message(STATUS "chromium not found: the browser test of report.html is not added (tools/install-deps.sh installs it)")
  endif()
endif()

# report.js must parse. Without node the test is still listed, as disabled (not run).
find_program(HEPTAPLAN_NODE node)
add_test(NAME lint_report_js COMMAND ${HEPTAPLAN_NODE} --check ${PROJECT_SOURCE_DIR}/src/report/assets/report.js)
set_tests_properties(lint_report_js PROPERTIES LABELS lint TIMEOUT 60)
if(NOT HEPTAPLAN_NODE)
  set_tests_properties(lint_report_js PROPERTIES DISABLED TRUE)
  message(STATUS "node not found: report.js is not syntax-checked (lint_report_js is disabled)")
endif()

# The installed package as a user sees it: find_package(heptaplan COMPONENTS core) and a plan,
# with the io and report dependencies unfindable; and the installed headers checked
# (tests/cmake/consumer.cmake), built with the flags this build gives every target (warnings).
# Not in the sanitizer build: it would build and install again what the normal build checks.
if(NOT HEPTAPLAN_SANITIZE)
  get_directory_property(consumer_options DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
  get_directory_property(consumer_definitions DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_DEFINITIONS)
  get_directory_property(consumer_link_options DIRECTORY ${PROJECT_SOURCE_DIR} LINK_OPTIONS)
  list(TRANSFORM consumer_definitions PREPEND -D)
  string(JOIN " " consumer_cxx_flags ${CMAKE_CXX_FLAGS} ${consumer_options} ${consumer_definitions})
  string(JOIN " " consumer_linker_flags ${CMAKE_EXE_LINKER_FLAGS} ${consumer_link_options})
  add_test(NAME consumer_of_installed_core
    COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/consumer/prefix
      -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DBINARY=${CMAKE_BINARY_DIR}/consumer/build
      -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DCXX=${CMAKE_CXX_COMPILER}
      -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
      "-DCXX_FLAGS=${consumer_cxx_flags}" "-DLINKER_FLAGS=${consumer_linker_flags}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/consumer.cmake)
  set_tests_properties(consumer_of_installed_core PROPERTIES TIMEOUT 300 LABELS install)
endif()

# The code stays in the house style (.clang-format); listed as disabled without clang-format.
find_program(HEPTAPLAN_CLANG_FORMAT NAMES clang-format clang-format-14)
file(GLOB_RECURSE heptaplan_formatted CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp ${PROJECT_SOURCE_DIR}/include/*.hpp
  ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.hpp ${PROJECT_SOURCE_DIR}/examples/*.cpp
  ${PROJECT_SOURCE_DIR}/python/src/*.cpp ${PROJECT_SOURCE_DIR}/python/src/*.hpp)
add_test(NAME clang_format COMMAND ${HEPTAPLAN_CLANG_FORMAT} --dry-run --Werror ${heptaplan_formatted})
set_tests_properties(clang_format PROPERTIES LABELS lint TIMEOUT 120)
if(NOT HEPTAPLAN_CLANG_FORMAT)
  set_tests_properties(clang_format PROPERTIES DISABLED TRUE)
  message(STATUS "clang-format not found: the style check (clang_format) is disabled")
endif()
