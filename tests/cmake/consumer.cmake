# ctest driver (tests/CMakeLists.txt): install BUILD into PREFIX, check the installed headers,
# then configure, build and run the project in SOURCE (tests/consumer) against PREFIX in BINARY
# with yaml-cpp, nlohmann_json and pkg-config unfindable: heptaplan::core must need none of them.
# GENERATOR, MAKE_PROGRAM, CXX, LAUNCHER, BUILD_TYPE, CXX_FLAGS, LINKER_FLAGS: as the build's.
cmake_minimum_required(VERSION 3.20)  # script mode: IN_LIST, POP_FRONT
file(REMOVE_RECURSE ${PREFIX} ${BINARY})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX})

# Every installed header's quoted includes must be installed too (a public header that reaches
# into src/ compiles in the build tree, not here), and the core's headers, with everything they
# include, must not include a header of the dependencies it keeps private.
set(roots ${PREFIX}/include ${PREFIX}/include/heptaplan/internal)
set(forbidden "^(yaml-cpp/|nlohmann/|cairo|fontconfig/|pagmo/|tbb/|oneapi/)")
file(GLOB_RECURSE headers ${PREFIX}/include/heptaplan/*.hpp)
file(GLOB queue ${PREFIX}/include/heptaplan/*.hpp)  # the core's public headers
set(problems "")
set(core_closure "")
foreach(header IN LISTS headers)
  get_filename_component(here ${header} DIRECTORY)
  file(STRINGS ${header} lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "include[ \t]*([<\"])([^>\"]+)[>\"]")
      continue()
    endif()
    set(name ${CMAKE_MATCH_2})
    if(CMAKE_MATCH_1 STREQUAL "<" AND NOT name MATCHES "^heptaplan/")
      if(name MATCHES "${forbidden}")
        list(APPEND forbidden_of_${header} ${name})
      endif()
      continue()
    endif()
    set(found "")
    foreach(dir IN ITEMS ${here} ${roots})
      if(NOT found AND EXISTS ${dir}/${name})
        get_filename_component(found ${dir}/${name} ABSOLUTE)
      endif()
    endforeach()
    if(found)
      list(APPEND includes_of_${header} ${found})
    else()
      string(APPEND problems "  ${header} includes \"${name}\", which is not installed\n")
    endif()
  endforeach()
endforeach()
while(queue)
  list(POP_FRONT queue header)
  if(header IN_LIST core_closure)
    continue()
  endif()
  list(APPEND core_closure ${header})
  list(APPEND queue ${includes_of_${header}})
  foreach(name IN LISTS forbidden_of_${header})
    string(APPEND problems "  ${header} (reached from the core's headers) includes <${name}>\n")
  endforeach()
endwhile()
if(problems)
  message(FATAL_ERROR "installed headers:\n${problems}")
endif()
list(LENGTH headers n_headers)
list(LENGTH core_closure n_core)
message(STATUS "${n_headers} installed headers include only installed ones; the ${n_core} the core's reach include no private dependency")

set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR}
  -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM} -DCMAKE_CXX_COMPILER=${CXX} ${launcher} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}"
  -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON)
file(STRINGS ${BINARY}/CMakeCache.txt config_dir REGEX "^heptaplan_DIR:")
if(NOT config_dir MATCHES "=${PREFIX}/")
  message(FATAL_ERROR "the consumer found another heptaplan: ${config_dir}")
endif()
run("building the consumer" ${CMAKE_COMMAND} --build ${BINARY})
# The installed module, found through the run path the installed core gives its users.
file(REAL_PATH ${PREFIX} real_prefix)  # as /proc/self/maps names it
run("the consumer's plan" ${BINARY}/plan_in_code ${real_prefix})
message(STATUS "the consumer planned its scene through heptaplan::core alone, sade in ${PREFIX}'s module")
