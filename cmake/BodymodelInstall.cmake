# Install rules and the CMake package (find_package(bodymodel CONFIG)); docs/install.md says
# what lands where. Each library installs itself with one line in its own CMakeLists.txt,
#   bodymodel_install_library(bodymodel_<name>)
# and is then bodymodel::<name> in the package. The top CMakeLists.txt calls
# bodymodel_install_package() once, after all libraries, to write the package files.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BODYMODEL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/bodymodel)

# Installs a library target named bodymodel_<name> as bodymodel::<name>, with its public
# headers (the calling directory's include/, which holds include/bodymodel/...).
function(bodymodel_install_library target)
  if(NOT target MATCHES "^bodymodel_(.+)$")
    message(FATAL_ERROR "bodymodel_install_library: '${target}' is not named bodymodel_<name>")
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${CMAKE_MATCH_1})
  install(TARGETS ${target} EXPORT bodymodelTargets
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.hpp")
endfunction()

# The package files (config, version, exported targets) and the documentation.
function(bodymodel_install_package)
  install(EXPORT bodymodelTargets NAMESPACE bodymodel:: DESTINATION ${BODYMODEL_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bodymodelConfig.cmake.in
    ${PROJECT_BINARY_DIR}/bodymodelConfig.cmake INSTALL_DESTINATION ${BODYMODEL_INSTALL_CMAKEDIR})
  # 0.x: a new minor version may change the API, so only X.Y.* satisfies a request for X.Y.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/bodymodelConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/bodymodelConfig.cmake ${PROJECT_BINARY_DIR}/bodymodelConfigVersion.cmake
    ${PROJECT_SOURCE_DIR}/cmake/BodymodelOpenCascade.cmake
    DESTINATION ${BODYMODEL_INSTALL_CMAKEDIR})
  # docs/ keeps its name, so that the README's docs/... references hold in the installed copy.
  install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})
endfunction()
