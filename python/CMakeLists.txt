# The Python package: the pybind11 module heptaplan._heptaplan and the pure-Python package
# around it (python/heptaplan), laid out in ${CMAKE_BINARY_DIR}/python/heptaplan so that the build
# tree is importable (PYTHONPATH=build/python), and installed into Debian's dist-packages.

# The libraries the module links: all three floors.
set(heptaplan_python_libraries heptaplan_core heptaplan_io heptaplan_report)

set(heptaplan_python_dir ${CMAKE_BINARY_DIR}/python/heptaplan)

pybind11_add_module(_heptaplan MODULE NO_EXTRAS
  src/module.cpp src/problem.cpp src/result.cpp src/io.cpp src/report.cpp src/checks.cpp src/obstruction.cpp)
target_link_libraries(_heptaplan PRIVATE ${heptaplan_python_libraries} heptaplan_internal_headers)  # the scene caps
target_compile_definitions(_heptaplan PRIVATE HEPTAPLAN_VERSION="${PROJECT_VERSION}")
# pybind11's templates are heavy to optimise and its glue is not where plans spend their time.
target_compile_options(_heptaplan PRIVATE -O2 -Wall -Wextra)
set_target_properties(_heptaplan PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${heptaplan_python_dir})
# A static library linked into a shared module must be position-independent.
set_target_properties(${heptaplan_python_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python files beside the module, copied whenever they change.
file(GLOB heptaplan_python_files CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/heptaplan/*.py ${CMAKE_CURRENT_SOURCE_DIR}/heptaplan/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/heptaplan/py.typed)
set(heptaplan_python_copies)
foreach(file IN LISTS heptaplan_python_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${heptaplan_python_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${heptaplan_python_dir}/${name}
    DEPENDS ${file} COMMENT "heptaplan/${name} into the build tree's package")
  list(APPEND heptaplan_python_copies ${heptaplan_python_dir}/${name})
endforeach()
add_custom_target(heptaplan_python ALL DEPENDS ${heptaplan_python_copies} _heptaplan)

# Where /usr/bin/python3 looks: /usr/lib/python3/dist-packages for Debian's own prefix, else
# PREFIX/lib/python3.X/dist-packages (/usr/local/lib/python3.11/dist-packages by default).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(heptaplan_python_site lib/python3/dist-packages)
else()
  set(heptaplan_python_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(HEPTAPLAN_PYTHON_INSTALL_DIR ${heptaplan_python_site} CACHE PATH
  "Where cmake --install puts the heptaplan package, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS _heptaplan LIBRARY DESTINATION ${HEPTAPLAN_PYTHON_INSTALL_DIR}/heptaplan)
install(FILES ${heptaplan_python_files} DESTINATION ${HEPTAPLAN_PYTHON_INSTALL_DIR}/heptaplan)

if(HEPTAPLAN_BUILD_TESTS)
  # Alone (RUN_SERIAL): one test measures that plans in two threads run in parallel.
  add_test(NAME python_tests
    COMMAND ${HEPTAPLAN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;HEPTAPLAN_CLI=$<TARGET_FILE:heptaplan_cli>;MPLBACKEND=Agg")
endif()
