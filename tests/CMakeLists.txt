# GoogleTest suites: one executable per layer; test files mirror the source paths.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Where tests find shipped fixtures, the samples and (when present) ../shared/realdata.
set(BODYMODEL_TEST_DEFINES
  BODYMODEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BODYMODEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BODYMODEL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  BODYMODEL_BINARY_PATH="$<TARGET_FILE:bodymodel>"
  BODYMODEL_VERSION="${PROJECT_VERSION}")

function(bodymodel_add_suite name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} bodymodel_warnings GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${BODYMODEL_TEST_DEFINES})
  if(name STREQUAL "test_app")
    add_dependencies(${name} bodymodel)  # runs the program
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

bodymodel_add_suite(test_modeler modeler bodymodel::modeler bodymodel::simulate
  TKernel CGAL::CGAL)
bodymodel_add_suite(test_importers importers bodymodel::importers
  TKXSBase TKSTEP TKIGES TKSTEPBase TKXDESTEP TKXDEIGES)
bodymodel_add_suite(test_exporters exporters bodymodel::exporters bodymodel::tracking bodymodel::pipeline bodymodel::importers bodymodel::simulate
  TKXSBase TKSTEP TKIGES TKSTEPBase TKBO assimp::assimp OpenMeshCore CGAL::CGAL nlohmann_json::nlohmann_json ZLIB::ZLIB)
bodymodel_add_suite(test_pipeline pipeline bodymodel::pipeline bodymodel::exporters bodymodel::simulate CGAL::CGAL)
bodymodel_add_suite(test_tracking tracking bodymodel::tracking bodymodel::pipeline bodymodel::importers nlohmann_json::nlohmann_json)
bodymodel_add_suite(test_simulate simulate bodymodel::simulate opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json)
# Reading, calibrating and segmenting the simulator's photos.
bodymodel_add_suite(test_photo photo bodymodel::photo bodymodel::simulate opencv_core opencv_imgproc opencv_imgcodecs fmt::fmt TIFF::TIFF ZLIB::ZLIB)
# Style: no function in modeler/src over 80 lines (a brace counter, scripts/function-lengths).
add_test(NAME Style.NoModelerFunctionIsLongerThan80Lines COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/function-lengths --limit 80)
# A program that links bodymodel::photo never loads imgcodecs, not even to read and write photos.
add_executable(photo_reader_probe probes/photo_reader_probe.cpp)
target_link_libraries(photo_reader_probe PRIVATE bodymodel::photo bodymodel_warnings)
add_test(NAME PhotoReader.NeverLoadsImgcodecs
  COMMAND photo_reader_probe ${PROJECT_SOURCE_DIR}/samples/albifrons/photo-lateral.png)
# Simulated digitizing of real fish meshes from ../shared/realdata (skipped when absent).
bodymodel_add_suite(test_realdata realdata bodymodel::importers bodymodel::pipeline bodymodel::exporters bodymodel::simulate CGAL::CGAL)
bodymodel_add_suite(test_app app bodymodel::pipeline bodymodel::importers bodymodel::exporters bodymodel::tracking bodymodel::simulate nlohmann_json::nlohmann_json)

# The installed package from a project outside this tree (tests/install/run_consumer.cmake):
# installs this build, so it runs after the build, with the build's compiler and launcher.
# Not in libFuzzer builds: their instrumented libraries need sanitizer flags the package lacks.
if(NOT BODYMODEL_BUILD_FUZZERS)
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONFIG=$<CONFIG> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DSESSION=${PROJECT_SOURCE_DIR}/samples/albifrons/session.txt -DVERSION=${PROJECT_VERSION}
      -DBINDIR=${CMAKE_INSTALL_BINDIR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
      -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DDOCDIR=${CMAKE_INSTALL_DOCDIR}
      -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      "-DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
  # One install at a time: cmake --install writes install_manifest.txt into the build tree.
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600 RESOURCE_LOCK bodymodel_install)
endif()

# report.html in a real browser: headless Chromium over the DevTools protocol (Debian's chromium
# and python3-websocket, scripts/debian-packages.txt); skipped (exit 77) when chromium is absent.
# Debian's python3, which has python3-websocket (a python3 first on PATH may not).
add_test(NAME report_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/exporters/browser/report_browser_test.py
    --program $<TARGET_FILE:bodymodel> --recipe ${PROJECT_SOURCE_DIR}/samples/albifrons/recipe.toml)
set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS browser)

add_subdirectory(fuzz)

# The full property set: 50 simulated operators per body (the default suite runs 10 per body),
# the bodies not yet within their floor included. Not in the default run
# (`ctest -LE "fuzz|property"`); run it with `ctest -L property`.
add_test(NAME operator_sessions_50 COMMAND test_realdata --gtest_filter=*OperatorSessions* --gtest_also_run_disabled_tests)
set_tests_properties(operator_sessions_50 PROPERTIES ENVIRONMENT BODYMODEL_PROPERTY_SESSIONS=50 LABELS property TIMEOUT 3600)
# The correction against photos on 12 simulated casts of two species (the default suite runs 4;
# tests/pipeline/test_photo_correction.cpp), about 6 minutes: `ctest -L correction`.
add_test(NAME photo_correction_12 COMMAND test_pipeline --gtest_filter=*TwelveCasts* --gtest_also_run_disabled_tests)
set_tests_properties(photo_correction_12 PROPERTIES LABELS "property;correction" TIMEOUT 1800)
# The correction against the top photo on 10 more simulated casts of two species (the default
# suite runs 4; tests/pipeline/test_dorsal_correction.cpp), about 3 minutes: `ctest -L correction`.
add_test(NAME dorsal_correction_10 COMMAND test_pipeline --gtest_filter=*TenCastsOfTwoSpecies* --gtest_also_run_disabled_tests)
set_tests_properties(dorsal_correction_10 PROPERTIES LABELS "property;correction" TIMEOUT 1800)
