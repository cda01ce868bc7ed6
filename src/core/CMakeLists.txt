# heptaplan::core: the method (model, path search, time scaling, certificates, plan, study).
# Only Eigen is in its interface; TBB stays in evolutionary_search.cpp, NLopt in the gradient
# searches (structured_search.cpp, duration_polish.cpp); Boost's headers (the R-tree) in
# world_index.cpp, needed only to build it. pagmo and OMPL are not linked: see heptaplan_pagmo
# and heptaplan_ompl.
heptaplan_component(core
  SOURCES
    math/interval.cpp
    math/polynomial.cpp
    model/geometry.cpp
    model/world.cpp
    model/world_index.cpp
    model/clearance_gradient.cpp
    model/kinematics.cpp
    model/dynamics.cpp
    model/joint_path.cpp
    pieces/hermite_path.cpp
    pieces/chain_family.cpp
    pieces/fastest_knots.cpp
    pieces/piecewise_search.cpp
    pieces/waypoint_search.cpp
    modules/module_loader.cpp
    path/genetic_algorithm.cpp
    path/feasibility.cpp
    path/evolutionary_search.cpp
    path/pagmo_module.cpp
    path/path_search.cpp
    path/limit_constraints.cpp
    path/duration_polish.cpp
    path/linear_family.cpp
    path/gene_model.cpp
    path/gene_scaling.cpp
    path/structured_search.cpp
    path/travel_gradient.cpp
    timing/time_scaling.cpp
    timing/grid_scan.cpp
    timing/motion_peaks.cpp
    timing/trajectory.cpp
    certify/certificate.cpp
    certify/torque_enclosure.cpp
    certify/torque_certificate.cpp
    certify/verify.cpp
    certify/obstruction.cpp
    options.cpp
    result.cpp
    plan.cpp
    study.cpp)
target_link_libraries(heptaplan_core PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt TBB::tbb $<BUILD_INTERFACE:Boost::headers>)

# heptaplan_pagmo: one lane of the search by pagmo2's optimizers (path/pagmo_lane.hpp), a module
# the core loads with dlopen when such an optimizer is selected, so that libpagmo's static
# initialisers (~9 ms of CPU, ~16 MB of pages) cost nothing to a process that does not use it.
# It links pagmo alone (heptaplan_module, cmake/heptaplan_component.cmake).
# The loaders take a module of this build tree only: both sides are compiled with its build id.
# An installed static core gives its users the installed modules' folder as run path, so that a
# relocated install finds its own.
if(NOT HEPTAPLAN_BUILD_ID)
  string(RANDOM LENGTH 16 HEPTAPLAN_BUILD_ID)
  set(HEPTAPLAN_BUILD_ID ${HEPTAPLAN_BUILD_ID} CACHE INTERNAL "Pairs the libraries with the modules of their build")
endif()
heptaplan_module(heptaplan_pagmo path/pagmo_lane.cpp Pagmo::pagmo)
# Whatever links the core finds the module built (a build-order dependency, not a link one).
add_dependencies(heptaplan_core heptaplan_pagmo)
set_source_files_properties(path/pagmo_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "HEPTAPLAN_PAGMO_FILE=\"heptaplan_pagmo${CMAKE_SHARED_MODULE_SUFFIX}\"")
# Where the modules are looked for (modules/module_loader.hpp), for both of them.
set_source_files_properties(modules/module_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "HEPTAPLAN_BUILD_ID=\"${HEPTAPLAN_BUILD_ID}\";HEPTAPLAN_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\";HEPTAPLAN_MODULE_INSTALL_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/heptaplan\"")

# heptaplan_ompl: OMPL's RRTConnect for the waypoint search (pieces/ompl_boundary.hpp), a module
# the core loads with dlopen on the first search, as heptaplan_pagmo: libompl and the Boost
# libraries it brings cost nothing to a process that does not search for waypoints. It links
# OMPL alone, not the core, and exports one symbol. Built only when OMPL is found; without it
# find_waypoints reports the module missing.
find_package(ompl QUIET)
if(OMPL_FOUND)
  # Debian's omplConfig.cmake also lists libboost_filesystem.so and friends, which libompl-dev
  # does not install; libompl.so already links them (as in bench/ompl).
  find_library(HEPTAPLAN_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
  heptaplan_module(heptaplan_ompl pieces/ompl_rrt.cpp ${HEPTAPLAN_OMPL_LIBRARY})
  target_include_directories(heptaplan_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  add_dependencies(heptaplan_core heptaplan_ompl)
else()
  message(STATUS "OMPL not found: heptaplan_ompl is not built (find_waypoints reports it missing)")
endif()
set_source_files_properties(pieces/waypoint_search.cpp PROPERTIES COMPILE_DEFINITIONS
  "HEPTAPLAN_OMPL_FILE=\"heptaplan_ompl${CMAKE_SHARED_MODULE_SUFFIX}\"")
target_link_options(heptaplan_core INTERFACE "$<INSTALL_INTERFACE:LINKER:-rpath,$<INSTALL_PREFIX>/${HEPTAPLAN_PAGMO_INSTALL_DIR}>")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/heptaplan/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heptaplan
  FILES_MATCHING PATTERN "*.hpp" PATTERN io EXCLUDE PATTERN report EXCLUDE)
# Eq. 9's gradient takes sqrt(1 + theta'^2) at every Simpson node. Without errno (never read
# here: the argument is at least 1) the compiler vectorises it; sqrt itself rounds the same.
set_source_files_properties(path/travel_gradient.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>")
