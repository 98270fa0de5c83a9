# `cmake --install`: the estimator as a library. Installs the static libraries gvins_common and
# gvins_estimator, their public headers (<folder>/include/gvins/... -> include/gvins/...) and a CMake package
# (lib/cmake/gvins), so that a program does find_package(gvins) and target_link_libraries(app gvins::estimator).
# The simulator and the tools are not installed: they are the test harness, not the navigation system.
# Compile flags (-Werror, sanitizers) are PRIVATE to our targets and stay out of the exported interface.
include(CMakePackageConfigHelpers)

set(GVINS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gvins)

install(TARGETS gvins_common gvins_estimator EXPORT gvinsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/include/ ${PROJECT_SOURCE_DIR}/estimator/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gvinsTargets NAMESPACE gvins:: DESTINATION ${GVINS_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/gvinsConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/gvinsConfig.cmake INSTALL_DESTINATION ${GVINS_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gvinsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gvinsConfig.cmake ${PROJECT_BINARY_DIR}/gvinsConfigVersion.cmake
        DESTINATION ${GVINS_INSTALL_CMAKEDIR})
