# bodymodel::modeler — the core: curve model, fairing, body frame, sweep, tessellation.
file(GLOB modeler_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_modeler STATIC ${modeler_sources})
add_library(bodymodel::modeler ALIAS bodymodel_modeler)
target_include_directories(bodymodel_modeler PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(bodymodel_modeler PUBLIC cxx_std_20)  # also for consumers of the installed headers
bodymodel_add_version_header(bodymodel_modeler)
target_link_libraries(bodymodel_modeler
  PUBLIC Eigen3::Eigen fmt::fmt bodymodel::opencascade_headers TKG3d TKG2d TKGeomBase TKGeomAlgo TKMath TKernel TKBRep TKTopAlgo TKPrim TKBO TKShHealing
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> CGAL::CGAL)
bodymodel_install_library(bodymodel_modeler)
