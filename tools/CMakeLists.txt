# The tools of the build, not part of `secular`:
#  - secular_codegen_tool: the build-time generator behind numeric/generated.cmake; it links only
#    secular_symbolic.
#  - secular_precompile: fills the build's cache of compiled code for the specs it ships.
add_executable(secular_codegen_tool ${CMAKE_CURRENT_SOURCE_DIR}/codegen_tool.cpp)
target_link_libraries(secular_codegen_tool PRIVATE secular_symbolic)
target_compile_options(secular_codegen_tool PRIVATE ${SECULAR_WARNINGS})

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
