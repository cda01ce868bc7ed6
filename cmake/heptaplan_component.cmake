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

# heptaplan_module(<name> <source> <library>...): the module <name> (core/modules/module_loader.hpp),
# built from one source file that links <library>... alone, not heptaplan's own libraries
# (--no-undefined proves it), and exports one symbol; a library loads it with dlopen on first
# use, so that a process that never uses it never maps its libraries. It goes into lib/heptaplan
# of the build tree as of the install, compiled with the build id the loader checks.
function(heptaplan_module name source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_definitions(${name} PRIVATE HEPTAPLAN_BUILD_ID="${HEPTAPLAN_BUILD_ID}")
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${HEPTAPLAN_PAGMO_BUILD_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(NOT HEPTAPLAN_SANITIZE AND NOT HEPTAPLAN_FUZZ)  # clang's sanitizer runtimes live in the executable
    target_link_options(${name} PRIVATE LINKER:--no-undefined)
  endif()
  install(TARGETS ${name} LIBRARY DESTINATION ${HEPTAPLAN_PAGMO_INSTALL_DIR})
endfunction()
