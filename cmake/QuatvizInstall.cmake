# Install rules: headers, the library layers, and a relocatable quatvizConfig.cmake so that
# find_package(quatviz) gives quatviz::core (and the layers above it as they are built).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(quatviz_libraries GLOBAL PROPERTY QUATVIZ_LIBRARIES)
install(TARGETS ${quatviz_libraries}
  EXPORT quatvizTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/quatviz DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(quatviz_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/quatviz)
install(EXPORT quatvizTargets NAMESPACE quatviz:: DESTINATION ${quatviz_cmake_dir})
configure_package_config_file(cmake/quatvizConfig.cmake.in
  ${PROJECT_BINARY_DIR}/quatvizConfig.cmake
  INSTALL_DESTINATION ${quatviz_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quatvizConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/quatvizConfig.cmake
  ${PROJECT_BINARY_DIR}/quatvizConfigVersion.cmake
  DESTINATION ${quatviz_cmake_dir})
