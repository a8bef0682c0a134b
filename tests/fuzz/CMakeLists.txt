# Fuzz targets: every reader has one (tests/fuzz/fuzz_<reader>.cpp defining
# LLVMFuzzerTestOneInput), with seeds and minimized crash inputs in corpus/<reader>/.
#  - Always: replay_<reader> feeds every corpus file through the target; it runs in the
#    default suite, so kept crash inputs stay regression tests.
#  - With -DBODYMODEL_BUILD_FUZZERS=ON and clang: fuzz_<reader> is a real libFuzzer
#    binary, registered under the CTest label "fuzz" (outside the default suite) and
#    bounded by BODYMODEL_FUZZ_SECONDS. scripts/run-fuzz does all of it.
set(BODYMODEL_FUZZ_SECONDS 30 CACHE STRING "Time bound of each fuzz run, seconds")
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "fuzz_" "" reader ${stem})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader})
  set(libs bodymodel::importers bodymodel::modeler bodymodel::tracking bodymodel::photo)
  if(BODYMODEL_BUILD_FUZZERS)
    add_executable(${stem} ${src})
    target_link_libraries(${stem} PRIVATE ${libs})
    target_compile_options(${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_test(NAME ${stem}
      COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
              $<TARGET_FILE:${stem}> -max_total_time=${BODYMODEL_FUZZ_SECONDS} -timeout=10
              -rss_limit_mb=4096 ${CMAKE_CURRENT_BINARY_DIR}/work_${reader} ${corpus})
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work_${reader})
    set_tests_properties(${stem} PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    add_executable(replay_${reader} ${src} replay_main.cpp)
    target_link_libraries(replay_${reader} PRIVATE ${libs})
    add_test(NAME fuzz_replay_${reader} COMMAND replay_${reader} ${corpus})
  endif()
endforeach()
