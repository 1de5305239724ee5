# The public face: include/secular/*.h (#include <secular/secular.h>) and the target
# secular::secular a user links, in the build and from the installed package
# (cmake/secular_install.cmake, docs/library.md). Only these headers are the library's promise;
# the internal ones they include are installed beside them, not meant to be included.
add_library(secular_library INTERFACE)
add_library(secular::secular ALIAS secular_library)
set_target_properties(secular_library PROPERTIES EXPORT_NAME secular)
target_include_directories(secular_library INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(secular_library INTERFACE cxx_std_20)
# The tree defines the version for every file (CMakeLists.txt); a user's program gets it here.
target_compile_definitions(secular_library INTERFACE "$<INSTALL_INTERFACE:SECULAR_VERSION=\"${PROJECT_VERSION}\">")
target_link_libraries(secular_library INTERFACE secular_study secular_verify)

install(TARGETS secular_library EXPORT secularTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/secular DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")

include(CMakePackageConfigHelpers)
install(EXPORT secularTargets NAMESPACE secular:: DESTINATION ${SECULAR_INSTALL_CMAKE} FILE secularTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/secularConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/secularConfig.cmake
                              INSTALL_DESTINATION ${SECULAR_INSTALL_CMAKE})
# 0.x: a minor version may change the face.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/secularConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/secularConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/secularConfigVersion.cmake
        DESTINATION ${SECULAR_INSTALL_CMAKE})
