# Google Benchmark programs: speed and memory targets live here, not in unit tests.
find_package(benchmark CONFIG REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE bodymodel::pipeline bodymodel::importers bodymodel::exporters bodymodel::modeler bodymodel::tracking bodymodel::photo
    benchmark::benchmark TKXSBase TKSTEP TKIGES TKSTEPBase TKMesh TKOffset TKTopAlgo assimp::assimp OpenMeshCore CGAL::CGAL
    nlohmann_json::nlohmann_json)
  target_compile_definitions(${stem} PRIVATE BODYMODEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BODYMODEL_PROGRAM="$<TARGET_FILE:bodymodel>")
  add_dependencies(${stem} bodymodel)
endforeach()
