# bodymodel::tracking — the tracking side: DOF sequences (reader, cubic-spline interpolation,
# zero-phase Butterworth filtering).
add_library(bodymodel_tracking STATIC
  src/butterworth.cpp
  src/cubic_spline.cpp
  src/dense_sequence.cpp
  src/dof_sequence.cpp)
add_library(bodymodel::tracking ALIAS bodymodel_tracking)
target_include_directories(bodymodel_tracking PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_tracking
  PUBLIC bodymodel::modeler Eigen3::Eigen
  PRIVATE bodymodel::importers $<BUILD_INTERFACE:bodymodel_warnings>)
bodymodel_install_library(bodymodel_tracking)
