# bodymodel::tracking — the tracking side: the poseable 8-DOF model (posing, tracking.json,
# electrosensory tables, camera projection and overlays) and DOF sequences (reader,
# cubic-spline interpolation, zero-phase Butterworth filtering).
add_library(bodymodel_tracking STATIC
  src/bend_table.cpp
  src/butterworth.cpp
  src/camera.cpp
  src/cubic_spline.cpp
  src/dense_sequence.cpp
  src/dof_sequence.cpp
  src/electrosensory.cpp
  src/model_from_build.cpp
  src/pose.cpp
  src/tracking_json.cpp)
add_library(bodymodel::tracking ALIAS bodymodel_tracking)
target_include_directories(bodymodel_tracking PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_tracking
  PUBLIC bodymodel::modeler Eigen3::Eigen
  PRIVATE bodymodel::importers $<BUILD_INTERFACE:bodymodel_warnings> nlohmann_json::nlohmann_json opencv_core opencv_imgproc PNG::PNG)
bodymodel_install_library(bodymodel_tracking)
