# OpenCASCADE 7.6's CMake targets (TKernel, TKG3d, ...) carry no include path: the package
# gives it in OpenCASCADE_INCLUDE_DIR. This imported target carries it, so that our targets
# depend on it like on any other target. Both the build and the installed package config
# (bodymodelConfig.cmake) include this file after finding OpenCASCADE, so the exported
# targets take the path from the OpenCASCADE found on the consumer's machine.
# Imported targets' include paths are SYSTEM: OCC's headers raise no warnings in our code.
if(NOT TARGET bodymodel::opencascade_headers)
  add_library(bodymodel::opencascade_headers INTERFACE IMPORTED)
  set_target_properties(bodymodel::opencascade_headers PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OpenCASCADE_INCLUDE_DIR}")
endif()
