# run(COMMAND...) for the project's `cmake -P` test scripts (tests/consumer,
# apps/python/tests): runs the command (in RUN_DIRECTORY when the script sets it), stops
# the script with the command line, its exit code and both outputs when it fails, and
# leaves its standard output in run_output.
function(run)
  set(_wd)
  if(DEFINED RUN_DIRECTORY)
    set(_wd WORKING_DIRECTORY ${RUN_DIRECTORY})
  endif()
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err ${_wd})
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGV}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()
