# bodymodel::importers — digitizer text/CSV/OBJ/IGES/STEP readers; each parses from a stream.
file(GLOB importer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_importers STATIC ${importer_sources})
add_library(bodymodel::importers ALIAS bodymodel_importers)
target_include_directories(bodymodel_importers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_importers
  PUBLIC bodymodel::modeler
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> TKXSBase TKSTEP TKIGES TKSTEPBase TKSTEPAttr TKSTEP209 TKXDESTEP TKXDEIGES
          assimp::assimp OpenMeshCore)
bodymodel_install_library(bodymodel_importers)
