# ctest driver (tests/CMakeLists.txt): run CLI with ARGS into OUT (exit 0 or 1: a scene with no
# path still draws), then CHECKER (PYTHON) on OUT with CHECK_ARGS.
file(REMOVE_RECURSE ${OUT})
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${CLI} ${args} -o ${OUT} RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc GREATER 1)
  message(FATAL_ERROR "heptaplan ${ARGS} exited ${rc}")
endif()
execute_process(COMMAND ${PYTHON} ${CHECKER} ${OUT} ${CHECK_ARGS} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${CHECKER} exited ${rc} on ${OUT}")
endif()
