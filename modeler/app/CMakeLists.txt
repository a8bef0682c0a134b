# The `bodymodel` command-line program: argument handling and printing around the library.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bodymodel ${app_sources})
target_link_libraries(bodymodel PRIVATE bodymodel::pipeline bodymodel::importers bodymodel::exporters bodymodel::tracking bodymodel::simulate bodymodel::modeler
  bodymodel_warnings CLI11::CLI11 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
install(TARGETS bodymodel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
