# bodymodel::modeler — the core: curve model, fairing, body frame, sweep, tessellation.
file(GLOB modeler_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_modeler STATIC ${modeler_sources})
add_library(bodymodel::modeler ALIAS bodymodel_modeler)
target_include_directories(bodymodel_modeler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(bodymodel_modeler SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(bodymodel_modeler
  PUBLIC Eigen3::Eigen fmt::fmt TKG3d TKG2d TKGeomBase TKGeomAlgo TKMath TKernel TKBRep TKTopAlgo TKPrim TKBO TKShHealing
  PRIVATE bodymodel_warnings CGAL::CGAL tomlplusplus::tomlplusplus)
