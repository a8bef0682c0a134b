# Shared by the install tests, which run as `cmake -P` scripts: a command that stops the test
# with its output when it fails, and installing the build into a fresh scratch prefix.

# Runs a command (in RUN_DIRECTORY when set); on failure stops the test with its output.
# Leaves its standard output in run_output.
function(run what)
  set(where)
  if(DEFINED RUN_DIRECTORY)
    set(where WORKING_DIRECTORY ${RUN_DIRECTORY})
  endif()
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err ${where})
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# Empties WORK_DIR and installs BUILD_DIR (configuration CONFIG, when set) into WORK_DIR/prefix;
# sets `prefix`.
macro(install_build_into_scratch_prefix)
  set(prefix ${WORK_DIR}/prefix)
  file(REMOVE_RECURSE ${WORK_DIR})
  file(MAKE_DIRECTORY ${WORK_DIR})
  set(config_args)
  if(CONFIG)
    set(config_args --config ${CONFIG})
  endif()
  run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})
endmacro()
