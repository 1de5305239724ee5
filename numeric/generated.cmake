# Code generated from derivations/*.yaml at build time (symbolic/codegen/codegen.h), into
# ${CMAKE_BINARY_DIR}/generated/ (never committed), compiled into secular_generated, which the
# tests of the generator and the benchmarks link. The tool itself compiles generated code at
# run time (numeric/jit/); it does not link this library. A change to a spec (or to the
# generator) regenerates and rebuilds.
#
# The generator is a small tool linking only secular_symbolic (tools/codegen_tool.cpp), so
# there is no cycle with the `secular` executable, which links secular_numeric.

set(SECULAR_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
file(GLOB SECULAR_SPECS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/derivations/*.yaml)
list(FILTER SECULAR_SPECS EXCLUDE REGEX "\\.(claims|labels)\\.yaml$")
set(SECULAR_GENERATED_SOURCES)
foreach(spec IN LISTS SECULAR_SPECS)
  get_filename_component(stem ${spec} NAME_WLE)
  set(header ${SECULAR_GENERATED_DIR}/generated_${stem}.h)
  set(source ${SECULAR_GENERATED_DIR}/generated_${stem}.cpp)
  add_custom_command(OUTPUT ${header} ${source}
                     COMMAND secular_codegen_tool ${spec} ${SECULAR_GENERATED_DIR}
                     DEPENDS ${spec} secular_codegen_tool
                     COMMENT "Generating C++ from derivations/${stem}.yaml"
                     VERBATIM)
  list(APPEND SECULAR_GENERATED_SOURCES ${header} ${source})
endforeach()
set(SECULAR_GENERATED_REGISTRY ${SECULAR_GENERATED_DIR}/generated_registry.cpp)
add_custom_command(OUTPUT ${SECULAR_GENERATED_REGISTRY}
                   COMMAND secular_codegen_tool --registry ${SECULAR_GENERATED_REGISTRY} ${SECULAR_SPECS}
                   DEPENDS ${SECULAR_SPECS} secular_codegen_tool
                   COMMENT "Generating the table of generated systems"
                   VERBATIM)

add_library(secular_generated STATIC ${SECULAR_GENERATED_SOURCES} ${SECULAR_GENERATED_REGISTRY})
target_include_directories(secular_generated PUBLIC ${PROJECT_SOURCE_DIR} ${SECULAR_GENERATED_DIR})
target_compile_options(secular_generated PRIVATE ${SECULAR_WARNINGS})
# Each generated flow carries its DOP853 integrator, instantiated in the generated source on
# the flow's own right-hand side (numeric/dop853.h, header-only); the tests that link this
# fixture link secular_numeric through it.
target_link_libraries(secular_generated PUBLIC secular_numeric)
