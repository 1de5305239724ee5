# The installed package (`cmake --install build --prefix P`, include/CMakeLists.txt): each library
# of the tree calls secular_install_library() from its own CMakeLists.txt, so that a folder
# added, moved or renamed carries its install rule with it and no header is listed by name.
#
#   P/include/secular/*.h                  the public face (include/secular/), what a user includes
#   P/include/secular/internal/<folder>/   every header of each library's folder, as the tree
#                                          spells them ("symbolic/spec/spec.h"): the public headers
#                                          include them, a user does not
#   P/lib/libsecular_<name>.a              the static libraries
#   P/lib/cmake/secular/                   secularConfig.cmake, its version file and the targets
include(GNUInstallDirs)

set(SECULAR_INSTALL_INTERNAL ${CMAKE_INSTALL_INCLUDEDIR}/secular/internal)
set(SECULAR_INSTALL_CMAKE ${CMAKE_INSTALL_LIBDIR}/cmake/secular)
# Every library's include directories: the repository root in the build, the internal headers'
# root once installed (so "symbolic/spec/spec.h" resolves in both).
set(SECULAR_INCLUDE_DIRS "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${SECULAR_INSTALL_INTERNAL}>")

# secular_install_library(TARGET): TARGET (secular_NAME) into the export set as secular::NAME,
# and the headers of the calling folder and its subfolders under P/include/secular/internal/.
function(secular_install_library target)
  string(REGEX REPLACE "^secular_" "" export_name "${target}")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT secularTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${SECULAR_INSTALL_INTERNAL}/${folder}
          FILES_MATCHING PATTERN "*.h")
endfunction()
