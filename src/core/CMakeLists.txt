# heptaplan::core: the method (model, path search, time scaling, certificates, planner, study).
# Only Eigen is in its interface; pagmo and TBB stay in evolutionary_search.cpp.
heptaplan_component(core
  SOURCES
    math/polynomial.cpp
    model/geometry.cpp
    model/world.cpp
    model/kinematics.cpp
    model/dynamics.cpp
    model/joint_path.cpp
    path/genetic_algorithm.cpp
    path/feasibility.cpp
    path/evolutionary_search.cpp
    path/path_search.cpp
    timing/time_scaling.cpp
    certify/certificate.cpp
    certify/torque_certificate.cpp
    certify/verify.cpp
    planner.cpp
    study.cpp
  # planner.hpp still includes path_search.hpp and time_scaling.hpp (for GaIndividual and
  # DurationProfile); drop these once the public headers carry their own types.
  INTERNAL_HEADERS
    core/deadline.hpp
    core/certify/certificate.hpp
    core/path/genetic_algorithm.hpp
    core/path/path_search.hpp
    core/timing/time_scaling.hpp)
target_link_libraries(heptaplan_core PUBLIC Eigen3::Eigen PRIVATE Pagmo::pagmo TBB::tbb)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/heptaplan/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heptaplan
  FILES_MATCHING PATTERN "*.hpp" PATTERN io EXCLUDE PATTERN report EXCLUDE)
