# bodymodel::simulate — the simulated cast: an analytic truth body, a traced MicroScribe
# session of it, its reference photo and truth.json. Not part of the core: only the
# `bodymodel simulate` command and the tests use it.
file(GLOB simulate_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bodymodel_simulate STATIC ${simulate_sources})
add_library(bodymodel::simulate ALIAS bodymodel_simulate)
target_include_directories(bodymodel_simulate PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_simulate
  PUBLIC bodymodel::modeler
  PRIVATE $<BUILD_INTERFACE:bodymodel_warnings> nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus opencv_core opencv_imgproc bodymodel::photo)
bodymodel_install_library(bodymodel_simulate)
