# bodymodel::exporters — mesh, CAD, tracking-model, report and manifest writers.
file(GLOB exporter_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_exporters STATIC ${exporter_sources})
add_library(bodymodel::exporters ALIAS bodymodel_exporters)
target_include_directories(bodymodel_exporters PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_exporters
  PUBLIC bodymodel::modeler bodymodel::tracking nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> TKXSBase TKSTEP TKIGES TKSTEPBase TKSTEPAttr TKSTEP209
          assimp::assimp OpenMeshCore CGAL::CGAL ZLIB::ZLIB OpenSSL::Crypto)
bodymodel_install_library(bodymodel_exporters)
