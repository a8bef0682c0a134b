# bodymodel::photo — reference photos: reading (PNG, JPEG, TIFF through OpenCV's imgcodecs),
# the printed grid's calibration (mm <-> px) and the fish's silhouette. imgcodecs is not
# linked: the reader opens it (by its soname) on the first read, so that a program linking
# this library does not load imgcodecs' ~140 shared libraries at every start (docs/photo.md).
file(GLOB photo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_photo STATIC ${photo_sources})
add_library(bodymodel::photo ALIAS bodymodel_photo)
target_include_directories(bodymodel_photo PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_photo
  PUBLIC bodymodel::modeler
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> fmt::fmt opencv_core opencv_imgproc CGAL::CGAL ${CMAKE_DL_LIBS})
# The headers only (for the function's type); the soname is what dlopen looks for at run time.
target_include_directories(bodymodel_photo SYSTEM PRIVATE $<TARGET_PROPERTY:opencv_imgcodecs,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(bodymodel_photo PRIVATE BODYMODEL_IMGCODECS_LIBRARY="$<TARGET_SONAME_FILE_NAME:opencv_imgcodecs>")
bodymodel_install_library(bodymodel_photo)
