# Installed headers, libraries, the olfsearch command and a package config, so that another
# project can find_package(olfsearch) and write its own policy against olfsearch::eval
# (examples/, docs/adding-a-policy.md):
#
#   PREFIX/bin/olfsearch
#   PREFIX/include/olfsearch/{plume,inference,policies,eval,stats,run,tune,reproduce}/*.hpp
#   PREFIX/lib/libolfsearch_*.a, PREFIX/lib/cmake/olfsearch/    olfsearch::plume ... ::reproduce, ::testing
#   PREFIX/share/olfsearch/plots/                                    the plotting scripts
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OLFSEARCH_INSTALL_TARGETS olfsearch_plume olfsearch_inference olfsearch_policies olfsearch_eval olfsearch_stats
    olfsearch_run olfsearch_tune olfsearch_reproduce olfsearch_testing olfsearch_pcg)
# Headers go under include/olfsearch/ so that generic module names (plume/, eval/) do not
# land at the top of a shared include directory; the exported targets add that directory,
# so that an outside project includes them exactly as the library does.
install(TARGETS ${OLFSEARCH_INSTALL_TARGETS} EXPORT olfsearchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/olfsearch)
foreach(module plume inference policies eval testing stats run tune reproduce)
  # Kernels and hashes are not API: no installed header includes them.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/olfsearch/${module}
          FILES_MATCHING PATTERN "*.hpp"
          PATTERN "entropy_kernel.hpp" EXCLUDE PATTERN "fnv1a.hpp" EXCLUDE)
endforeach()
install(TARGETS olfsearch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `olfsearch reproduce` looks for the plotting script in PREFIX/share/olfsearch/plots.
install(FILES ${PROJECT_SOURCE_DIR}/docs/plots/olfsearch_plots.py ${PROJECT_SOURCE_DIR}/docs/plots/store.py
              ${PROJECT_SOURCE_DIR}/docs/plots/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/olfsearch/plots)

# The libraries are static: what they link privately (SQLite, MPI) the consumer links too,
# so the package config must find it.
set(OLFSEARCH_CONFIG_WITH_MPI OFF)
if(OLFSEARCH_USE_MPI AND MPI_CXX_FOUND)
  set(OLFSEARCH_CONFIG_WITH_MPI ON)
endif()
install(EXPORT olfsearchTargets NAMESPACE olfsearch:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/olfsearch)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/olfsearchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/olfsearchConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/olfsearch)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/olfsearchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/olfsearchConfig.cmake ${PROJECT_BINARY_DIR}/olfsearchConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/olfsearch)
