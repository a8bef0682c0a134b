cmake_minimum_required(VERSION 3.25)
project(bodymodel VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(BODYMODEL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BODYMODEL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(BODYMODEL_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(BODYMODEL_BUILD_PYTHON "Build the Python module bodymodel (pybind11, numpy)" ON)

# The static libraries are linked into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Dependencies: all from Debian 12 packages (scripts/debian-packages.txt).
# CGAL puts its own FindOpenMesh/FindEigen3 on the module path; ask for CONFIG packages.
# The installed package finds the libraries' ones again: keep cmake/bodymodelConfig.cmake.in in step.
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(OpenCASCADE CONFIG REQUIRED)
find_package(CGAL CONFIG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(OpenMesh CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(OpenCV CONFIG REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(TIFF REQUIRED)
include(cmake/BodymodelOpenCascade.cmake)  # bodymodel::opencascade_headers: OCC's include path

# Install rules and the CMake package (docs/install.md); the generated version header.
include(cmake/BodymodelInstall.cmake)
include(cmake/BodymodelVersion.cmake)

# Warnings on for our own code only; third-party headers are included as SYSTEM.
add_library(bodymodel_warnings INTERFACE)
target_compile_options(bodymodel_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
  -Wno-deprecated-declarations
  -Wno-restrict)  # GCC 12 false positives inside std::string (GCC PR 105329)

# libFuzzer builds (clang): our own libraries get coverage and AddressSanitizer too, so that
# the fuzzers see inside the readers; tests/fuzz adds -fsanitize=fuzzer to the targets.
if(BODYMODEL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BODYMODEL_BUILD_FUZZERS needs clang: CC=clang CXX=clang++ cmake ... (scripts/run-fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

add_subdirectory(modeler)
add_subdirectory(importers)
add_subdirectory(tracking)
add_subdirectory(exporters)
add_subdirectory(pipeline)
add_subdirectory(photo)
add_subdirectory(simulate)
add_subdirectory(modeler/app)
bodymodel_install_package()

if(BODYMODEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BODYMODEL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
# Not in libFuzzer builds: a module with AddressSanitizer cannot be loaded into python3.
if(BODYMODEL_BUILD_PYTHON AND NOT BODYMODEL_BUILD_FUZZERS)
  add_subdirectory(python)
endif()
