file(GLOB SECULAR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Compiled once for `secular` and its layout probe below.
add_library(secular_cli OBJECT ${SECULAR_CLI_SOURCES})
target_include_directories(secular_cli PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(secular_cli PUBLIC secular_paper secular_verify)
target_compile_options(secular_cli PRIVATE ${SECULAR_WARNINGS})
add_executable(secular)
target_link_libraries(secular PRIVATE secular_cli)
# GiNaC, CLN and GMP linked in (CMakeLists.txt, secular_ginac): a faster start.
set_target_properties(secular PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} SECULAR_STATIC_GINAC ON)

# The same program with some KB of code and read-only data linked in first
# (tests/layout_padding.cpp), so that every address in it differs from `secular`'s, the type
# names GiNaC seeds its hashes with among them: tests/ compare what the two print
# (symbolic/algebra/canonical_order.h: the printed order must not follow the layout).
add_executable(secular_layout_probe ${PROJECT_SOURCE_DIR}/tests/layout_padding.cpp)
target_link_libraries(secular_layout_probe PRIVATE secular_cli)
set_target_properties(secular_layout_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} SECULAR_STATIC_GINAC ON)
# The first run after a build compiles nothing: the build's cache (tools/CMakeLists.txt).
add_dependencies(secular secular_prebuilt)
