# Relocatable CMake package: find_package(steepwalk CONFIG REQUIRED) gives steepwalk::<module> targets.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(steepwalk_targets GLOBAL PROPERTY STEEPWALK_EXPORTED_TARGETS)
install(TARGETS ${steepwalk_targets} EXPORT steepwalkTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/steepwalk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT steepwalkTargets NAMESPACE steepwalk:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/steepwalk)
configure_package_config_file(cmake/steepwalkConfig.cmake.in ${PROJECT_BINARY_DIR}/steepwalkConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/steepwalk)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/steepwalkConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/steepwalkConfig.cmake ${PROJECT_BINARY_DIR}/steepwalkConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/steepwalk)
