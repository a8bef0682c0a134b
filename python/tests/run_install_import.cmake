# Install test of the Python module (CTest labels "install" and "python"): installs the build
# tree into a fresh prefix and imports bodymodel from P/<MODULE_DIR> with nothing else on the
# path, then builds the shipped sample with it. Run by python/CMakeLists.txt as
# `cmake -D...=... -P run_install_import.cmake`, with:
#   BUILD_DIR   the bodymodel build tree (already built: this installs it, never builds it)
#   CONFIG      its configuration, for multi-config generators (may be empty)
#   WORK_DIR    scratch folder, emptied first: WORK_DIR/prefix
#   SOURCE_DIR  bodymodel's source tree (the sample is read from there)
#   PYTHON      the interpreter the module was built for
#   MODULE_DIR  where the module is installed, relative to the prefix (lib/python3/dist-packages)
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR WORK_DIR SOURCE_DIR PYTHON MODULE_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_install_import.cmake needs -D${var}=...")
  endif()
endforeach()

include(${SOURCE_DIR}/tests/install/common.cmake)
set(RUN_DIRECTORY ${SOURCE_DIR})  # the sample's path is relative to the source tree
install_build_into_scratch_prefix()
file(GLOB module ${prefix}/${MODULE_DIR}/bodymodel*.so)
if(NOT module)
  message(FATAL_ERROR "not installed: ${MODULE_DIR}/bodymodel*.so")
endif()

# Only the prefix on the path (-s: not the user's site-packages either), so the module found
# is the installed one; it must not need the build tree.
set(python_env ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${MODULE_DIR} PYTHONDONTWRITEBYTECODE=1)
# (Python statements go on lines of their own: a ';' would split the CMake argument.)
run("importing the installed module" ${python_env} ${PYTHON} -s -c "import bodymodel\nprint(bodymodel.__file__)")
string(STRIP "${run_output}" imported)
cmake_path(IS_PREFIX prefix "${imported}" NORMALIZE from_prefix)
if(NOT from_prefix)
  message(FATAL_ERROR "imported bodymodel from ${imported}, not from ${prefix}")
endif()

run("building the sample from Python" ${python_env} ${PYTHON} -s -c
  "import bodymodel\nm = bodymodel.build('samples/albifrons/recipe.toml')\nprint(m.low.vertices.shape, len(m.low.faces))")
message(STATUS "${run_output}")
if(NOT run_output STREQUAL "(86, 3) 90\n")
  message(FATAL_ERROR "unexpected output: '${run_output}', expected '(86, 3) 90'")
endif()
