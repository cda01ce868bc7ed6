# heptaplan_component(<name> SOURCES ...): the library heptaplan::<name>
# (file libheptaplan_<name>), with its own export set, so that find_package(heptaplan
# COMPONENTS <name>) loads only it and the components it builds on (heptaplanConfig.cmake.in).
# Public headers come from include/; the internal ones of src/ stay private to the build.
function(heptaplan_component name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES")
  set(target heptaplan_${name})
  add_library(${target} ${arg_SOURCES})
  add_library(heptaplan::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  install(TARGETS ${target} EXPORT heptaplan-${name}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT heptaplan-${name}-targets NAMESPACE heptaplan:: DESTINATION ${HEPTAPLAN_CMAKE_DIR})
endfunction()
