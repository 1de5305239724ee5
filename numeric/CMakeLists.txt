# The numeric module: integration (SUNDIALS, Boost.Odeint), envelopes, certification,
# and the run-time compilation of generated code (numeric/jit/).
file(GLOB SECULAR_NUMERIC_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/jit/*.cpp)

# The headers that generated code includes, embedded for run-time compilation, and the build
# id that stamps cached libraries (numeric/jit/embed.cmake): it changes with the generator.
set(SECULAR_JIT_HEADERS numeric/generated_registry.h numeric/integrator.h numeric/ode_system.h numeric/dop853.h numeric/taylor.h)
set(SECULAR_JIT_GENERATOR ${PROJECT_SOURCE_DIR}/symbolic/*/*.cpp ${PROJECT_SOURCE_DIR}/symbolic/*/*.h)
file(GLOB SECULAR_JIT_GENERATOR_FILES CONFIGURE_DEPENDS ${SECULAR_JIT_GENERATOR})
set(SECULAR_JIT_HEADER_FILES)
foreach(h IN LISTS SECULAR_JIT_HEADERS)
  list(APPEND SECULAR_JIT_HEADER_FILES ${PROJECT_SOURCE_DIR}/${h})
endforeach()
set(SECULAR_JIT_EMBEDDED ${CMAKE_BINARY_DIR}/jit/embedded.cpp)
add_custom_command(OUTPUT ${SECULAR_JIT_EMBEDDED}
                   COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SECULAR_JIT_EMBEDDED} -DROOT=${PROJECT_SOURCE_DIR}
                           "-DHEADERS=${SECULAR_JIT_HEADERS}" "-DGENERATOR=${SECULAR_JIT_GENERATOR}"
                           -P ${CMAKE_CURRENT_SOURCE_DIR}/jit/embed.cmake
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jit/embed.cmake ${SECULAR_JIT_HEADER_FILES} ${SECULAR_JIT_GENERATOR_FILES}
                   COMMENT "Embedding the headers of generated code and the build id"
                   VERBATIM)

add_library(secular_numeric STATIC ${SECULAR_NUMERIC_SOURCES} ${SECULAR_JIT_EMBEDDED})
target_include_directories(secular_numeric PUBLIC ${SECULAR_INCLUDE_DIRS})
target_link_libraries(secular_numeric PUBLIC secular_symbolic secular_parallel Eigen3::Eigen
                      SUNDIALS::cvode_shared SUNDIALS::arkode_shared Boost::headers ${CMAKE_DL_LIBS})
target_compile_options(secular_numeric PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_numeric)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/jit/compiled_system.cpp PROPERTIES COMPILE_DEFINITIONS
                            "SECULAR_DEFAULT_CXX=\"${CMAKE_CXX_COMPILER}\";SECULAR_PREBUILT_CACHE=\"${SECULAR_PREBUILT_CACHE}\"")

# The build-time generated systems of derivations/*.yaml (secular_generated): a test of the
# same generator and a fixture for benchmarks; no command needs them.
include(${CMAKE_CURRENT_SOURCE_DIR}/generated.cmake OPTIONAL)
