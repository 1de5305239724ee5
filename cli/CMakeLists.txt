file(GLOB SECULAR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# codegen_tool.cpp is the build-time generator (numeric/generated.cmake), not part of `secular`.
list(FILTER SECULAR_CLI_SOURCES EXCLUDE REGEX "/(codegen|precompile)_tool\\.cpp$")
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
# (symbolic/canonical_order.h: the printed order must not follow the layout).
add_executable(secular_layout_probe ${PROJECT_SOURCE_DIR}/tests/layout_padding.cpp)
target_link_libraries(secular_layout_probe PRIVATE secular_cli)
set_target_properties(secular_layout_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} SECULAR_STATIC_GINAC ON)

# The build's own cache of compiled code for the specs it ships (derivations/*.yaml), made by
# the same code as at run time (numeric/jit/); `secular` reads it first (SECULAR_PREBUILT_CACHE),
# so that the first run after a build compiles nothing.
add_executable(secular_precompile ${CMAKE_CURRENT_SOURCE_DIR}/precompile_tool.cpp)
target_link_libraries(secular_precompile PRIVATE secular_study)
target_compile_options(secular_precompile PRIVATE ${SECULAR_WARNINGS})
file(GLOB SECULAR_SHIPPED_SPECS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/derivations/*.yaml)
list(FILTER SECULAR_SHIPPED_SPECS EXCLUDE REGEX "\\.(claims|labels)\\.yaml$")
add_custom_command(OUTPUT ${SECULAR_PREBUILT_CACHE}/stamp
                   COMMAND secular_precompile ${SECULAR_PREBUILT_CACHE} ${SECULAR_SHIPPED_SPECS}
                   COMMAND ${CMAKE_COMMAND} -E touch ${SECULAR_PREBUILT_CACHE}/stamp
                   DEPENDS secular_precompile ${SECULAR_SHIPPED_SPECS}
                   COMMENT "Compiling the generated code of derivations/ into the build's cache"
                   VERBATIM)
add_custom_target(secular_prebuilt ALL DEPENDS ${SECULAR_PREBUILT_CACHE}/stamp)
add_dependencies(secular secular_prebuilt)
