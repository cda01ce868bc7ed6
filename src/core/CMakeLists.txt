# heptaplan::core: the method (model, path search, time scaling, certificates, plan, study).
# Only Eigen is in its interface; pagmo and TBB stay in evolutionary_search.cpp, NLopt in
# structured_search.cpp; Boost's headers (the R-tree) in world_index.cpp, needed only to build it.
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
    path/genetic_algorithm.cpp
    path/feasibility.cpp
    path/evolutionary_search.cpp
    path/path_search.cpp
    path/limit_constraints.cpp
    path/duration_polish.cpp
    path/gene_model.cpp
    path/structured_search.cpp
    path/travel_gradient.cpp
    timing/time_scaling.cpp
    timing/motion_peaks.cpp
    timing/trajectory.cpp
    certify/certificate.cpp
    certify/torque_enclosure.cpp
    certify/torque_certificate.cpp
    certify/verify.cpp
    options.cpp
    result.cpp
    plan.cpp
    study.cpp)
target_link_libraries(heptaplan_core PUBLIC Eigen3::Eigen PRIVATE Pagmo::pagmo NLopt::nlopt TBB::tbb $<BUILD_INTERFACE:Boost::headers>)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/heptaplan/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heptaplan
  FILES_MATCHING PATTERN "*.hpp" PATTERN io EXCLUDE PATTERN report EXCLUDE)
