file(GLOB SECULAR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# codegen_tool.cpp is the build-time generator (numeric/generated.cmake), not part of `secular`.
list(FILTER SECULAR_CLI_SOURCES EXCLUDE REGEX "/codegen_tool\\.cpp$")
add_executable(secular ${SECULAR_CLI_SOURCES})
target_include_directories(secular PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(secular PRIVATE secular_paper)
target_compile_options(secular PRIVATE ${SECULAR_WARNINGS})
set_target_properties(secular PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
