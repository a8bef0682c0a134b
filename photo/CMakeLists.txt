# bodymodel::photo — reference photos: reading (PNG, JPEG, TIFF with libpng, libjpeg-turbo and
# libtiff: OpenCV's imgcodecs would load ~140 shared libraries at every start, docs/photo.md),
# the printed grid's calibration (mm <-> px), the fish's silhouette, registration and figures.
file(GLOB photo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_photo STATIC ${photo_sources})
add_library(bodymodel::photo ALIAS bodymodel_photo)
target_include_directories(bodymodel_photo PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_photo
  PUBLIC bodymodel::modeler
  PUBLIC opencv_core  # codecs.hpp: cv::Mat
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> fmt::fmt opencv_imgproc CGAL::CGAL PNG::PNG ZLIB::ZLIB JPEG::JPEG TIFF::TIFF)
bodymodel_install_library(bodymodel_photo)
