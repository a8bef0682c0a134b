# A program outside the bodymodel tree that uses the installed package, as a user would
# (tests/install/run_consumer.cmake builds it against a fresh install prefix).
cmake_minimum_required(VERSION 3.25)
project(bodymodel_consumer LANGUAGES CXX)

find_package(bodymodel CONFIG REQUIRED)
foreach(target bodymodel::modeler bodymodel::importers bodymodel::exporters bodymodel::pipeline bodymodel::simulate bodymodel::tracking bodymodel::photo)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "the bodymodel package has no ${target}")
  endif()
endforeach()

add_executable(app main.cpp)
target_link_libraries(app bodymodel::pipeline)
