# bodymodel::pipeline — bodymodel::build(recipe): reads the recipe's files (and the lateral photo, for the
# correction) and runs every stage.
add_library(bodymodel_pipeline STATIC src/pipeline.cpp)
add_library(bodymodel::pipeline ALIAS bodymodel_pipeline)
target_include_directories(bodymodel_pipeline PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bodymodel_pipeline PUBLIC bodymodel::modeler bodymodel::importers PRIVATE bodymodel::photo fmt::fmt $<BUILD_INTERFACE:bodymodel_warnings>)
bodymodel_install_library(bodymodel_pipeline)
