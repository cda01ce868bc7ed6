# --markdown twice into a page with hand-written text around the markers: the text stays, the
# generated section is replaced, not repeated.
set(page ${OUT}/page.md)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${page} "# Title\n\nhand text\n\n<!-- heptaplan_vs_ompl: generated from here -->\nold\n<!-- heptaplan_vs_ompl: generated up to here -->\n\ntail text\n")
foreach(i 1 2)
  execute_process(COMMAND ${VS} --runs 1 --scene ${SCENE} --markdown ${page} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "heptaplan_vs_ompl exited ${rc}")
  endif()
endforeach()
file(READ ${page} text)
string(REGEX MATCHALL "generated from here" begins "${text}")
list(LENGTH begins n)
if(NOT n EQUAL 1 OR NOT text MATCHES "^# Title\n\nhand text\n\n<!--" OR NOT text MATCHES "\n\ntail text\n$"
   OR text MATCHES "\nold\n" OR NOT text MATCHES "\\| free_space \\| heptaplan \\|")
  message(FATAL_ERROR "unexpected page:\n${text}")
endif()
