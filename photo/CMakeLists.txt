# bodymodel::photo — reference photos: reading (PNG, JPEG, TIFF through OpenCV's imgcodecs),
# the printed grid's calibration (mm <-> px) and the fish's silhouette. The only library that
# links imgcodecs: a program that links bodymodel::photo loads imgcodecs (and the ~140 shared
# libraries behind it) at its start, so docs/photo.md says how the program should use it.
file(GLOB photo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_photo STATIC ${photo_sources})
add_library(bodymodel::photo ALIAS bodymodel_photo)
target_include_directories(bodymodel_photo PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_photo
  PUBLIC bodymodel::modeler
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)
bodymodel_install_library(bodymodel_photo)
