# Install test (CTest label "install"): installs the current build tree into a fresh prefix,
# checks what was installed, then configures, builds and runs tests/install/consumer against
# it with find_package(bodymodel CONFIG REQUIRED), as a user of the package would.
# Run by tests/CMakeLists.txt as `cmake -D...=... -P run_consumer.cmake`, with:
#   BUILD_DIR     the bodymodel build tree (already built: this installs it, never builds it)
#   CONFIG        its configuration, for multi-config generators (may be empty)
#   WORK_DIR      scratch folder, emptied first: WORK_DIR/prefix and WORK_DIR/consumer
#   CONSUMER_DIR  tests/install/consumer
#   SOURCE_DIR    bodymodel's source tree: the installed package must not name it
#   SESSION       the digitizer session the consumer reads
#   VERSION       the project version that `bodymodel --version` must print
#   BINDIR LIBDIR INCLUDEDIR DOCDIR   the build's GNUInstallDirs folders
#   GENERATOR CXX_COMPILER CXX_COMPILER_LAUNCHER BUILD_TYPE   the build's, for the consumer
#     (same compiler; the launcher, e.g. ccache, when the build has one)
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR WORK_DIR CONSUMER_DIR SOURCE_DIR SESSION VERSION BINDIR LIBDIR INCLUDEDIR DOCDIR
            GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake needs -D${var}=...")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)

# 1. Install.
install_build_into_scratch_prefix()
set(consumer ${WORK_DIR}/consumer)

# 2. What must be there.
foreach(file
    ${BINDIR}/bodymodel
    ${LIBDIR}/libbodymodel_modeler.a ${LIBDIR}/libbodymodel_importers.a ${LIBDIR}/libbodymodel_exporters.a
    ${LIBDIR}/libbodymodel_pipeline.a ${LIBDIR}/libbodymodel_simulate.a ${LIBDIR}/libbodymodel_tracking.a ${LIBDIR}/libbodymodel_photo.a
    ${INCLUDEDIR}/bodymodel/tracking/pose.hpp ${DOCDIR}/docs/tracking.md
    ${INCLUDEDIR}/bodymodel/photo/grid_calibration.hpp ${DOCDIR}/docs/photo.md
    ${INCLUDEDIR}/bodymodel/version.hpp ${INCLUDEDIR}/bodymodel/sweep.hpp ${INCLUDEDIR}/bodymodel/pipeline.hpp
    ${INCLUDEDIR}/bodymodel/exporters/outputs.hpp
    ${INCLUDEDIR}/bodymodel/importers/digitizer.hpp ${INCLUDEDIR}/bodymodel/exporters/cad_writers.hpp
    ${INCLUDEDIR}/bodymodel/tracking/dense_sequence.hpp
    ${LIBDIR}/cmake/bodymodel/bodymodelConfig.cmake ${LIBDIR}/cmake/bodymodel/bodymodelConfigVersion.cmake
    ${DOCDIR}/README.md ${DOCDIR}/docs/install.md)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()

# Installed headers include only installed headers.
file(GLOB_RECURSE headers ${prefix}/${INCLUDEDIR}/bodymodel/*.hpp)
foreach(header ${headers})
  file(STRINGS ${header} includes REGEX "^#include \"")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
    if(NOT EXISTS ${prefix}/${INCLUDEDIR}/${included})
      message(FATAL_ERROR "${header} includes \"${included}\", which is not installed")
    endif()
  endforeach()
endforeach()

# The package is relocatable (no absolute path into the source or build tree, where this
# prefix also lies) and does not export the build-only warnings target.
file(GLOB package_files ${prefix}/${LIBDIR}/cmake/bodymodel/*.cmake)
foreach(file ${package_files})
  file(READ ${file} text)
  foreach(needle ${SOURCE_DIR} ${BUILD_DIR} bodymodel_warnings)
    string(FIND "${text}" "${needle}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names ${needle}")
    endif()
  endforeach()
endforeach()

# 3. The installed program knows its version.
run("bodymodel --version" ${prefix}/${BINDIR}/bodymodel --version)
if(NOT run_output STREQUAL "bodymodel ${VERSION}\n")
  message(FATAL_ERROR "bodymodel --version printed '${run_output}', expected 'bodymodel ${VERSION}'")
endif()

# 4. A consumer project: configure (finding this prefix only), build, run.
set(launcher_args)
if(CXX_COMPILER_LAUNCHER)
  set(launcher_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER}")
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${consumer} -G ${GENERATOR}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher_args} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${consumer}/CMakeCache.txt found REGEX "^bodymodel_DIR:")
if(NOT found MATCHES "=${prefix}/")
  message(FATAL_ERROR "the consumer found another bodymodel: ${found}")
endif()
run("building the consumer" ${CMAKE_COMMAND} --build ${consumer} ${config_args})

set(app ${consumer}/app)
if(CONFIG AND NOT EXISTS ${app})
  set(app ${consumer}/${CONFIG}/app)  # multi-config generators
endif()
run("the consumer" ${app} ${SESSION})
message(STATUS "${run_output}")
string(REPLACE "." "\\." version_pattern "${VERSION}")
if(NOT run_output MATCHES "^bodymodel ${version_pattern}: [0-9]+ sections, 90 faces, 86 vertices; 10x4: 40 faces\n$")
  message(FATAL_ERROR "unexpected consumer output: ${run_output}")
endif()
