# The Python module `bodymodel` (pybind11), docs/python.md. Built as build/python/bodymodel*.so
# (PYTHONPATH=build/python) and installed into P/lib/python3/dist-packages, where Debian's
# python3 looks for the packages of the /usr prefix.
#
# Debian's interpreter, unless the user names another: numpy and pybind11 are its packages
# (scripts/debian-packages.txt), and the first python3 on PATH may be another one without them.
if(NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy REQUIRED)
find_package(pybind11 CONFIG REQUIRED)  # after Python3, so that it uses that interpreter

set(BODYMODEL_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "Where cmake --install puts the Python module, relative to the prefix")

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(bodymodel_python MODULE ${python_sources})
set_target_properties(bodymodel_python PROPERTIES
  OUTPUT_NAME bodymodel
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(bodymodel_python PRIVATE bodymodel::pipeline bodymodel::exporters bodymodel::tracking bodymodel::modeler
  bodymodel_warnings fmt::fmt)
install(TARGETS bodymodel_python LIBRARY DESTINATION ${BODYMODEL_PYTHON_INSTALL_DIR})

if(BODYMODEL_BUILD_TESTS)
  # One CTest test per TestCase class of each tests/test_*.py, run by the same interpreter.
  file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${test_files})
    get_filename_component(test_module ${test_file} NAME_WE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${test_file})
    file(STRINGS ${test_file} test_classes REGEX "^class [A-Za-z0-9_]+\\(unittest\\.TestCase\\)")
    foreach(line ${test_classes})
      string(REGEX REPLACE "^class ([A-Za-z0-9_]+)\\(.*" "\\1" case "${line}")
      add_test(NAME python.${case}
        COMMAND ${Python3_EXECUTABLE} -m unittest -v ${test_module}.${case}
        WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
      set_tests_properties(python.${case} PROPERTIES LABELS python TIMEOUT 600
        ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:bodymodel_python>;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endforeach()

  # The installed module, imported from a fresh prefix (tests/run_install_import.cmake).
  add_test(NAME python_install_import
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONFIG=$<CONFIG> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPYTHON=${Python3_EXECUTABLE} -DMODULE_DIR=${BODYMODEL_PYTHON_INSTALL_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_install_import.cmake)
  set_tests_properties(python_install_import PROPERTIES LABELS "install;python" TIMEOUT 600
    RESOURCE_LOCK bodymodel_install)
endif()
