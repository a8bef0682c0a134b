# bodymodel::tracking — the poseable tracking model: posing by 8 DOF, tracking.json,
# electrosensory tables, camera projection and overlays.
add_library(bodymodel_tracking STATIC
  src/bend_table.cpp
  src/camera.cpp
  src/electrosensory.cpp
  src/model_from_build.cpp
  src/pose.cpp
  src/tracking_json.cpp)
add_library(bodymodel::tracking ALIAS bodymodel_tracking)
target_include_directories(bodymodel_tracking PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_tracking
  PUBLIC bodymodel::modeler
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> nlohmann_json::nlohmann_json opencv_core opencv_imgproc PNG::PNG)
bodymodel_install_library(bodymodel_tracking)
