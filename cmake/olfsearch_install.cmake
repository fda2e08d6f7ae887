# Installed headers, libraries and a package config so that another project can
# find_package(olfsearch) and write its own policy against olfsearch::eval.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OLFSEARCH_INSTALL_TARGETS olfsearch_plume olfsearch_inference olfsearch_policies olfsearch_eval olfsearch_pcg)
install(TARGETS ${OLFSEARCH_INSTALL_TARGETS} EXPORT olfsearchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(module plume inference policies eval)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${module}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT olfsearchTargets NAMESPACE olfsearch:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/olfsearch)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/olfsearchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/olfsearchConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/olfsearch)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/olfsearchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/olfsearchConfig.cmake ${PROJECT_BINARY_DIR}/olfsearchConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/olfsearch)
