# The numeric module: integration (SUNDIALS, Boost.Odeint), envelopes, certification,
# and the code generated from derivations/*.yaml at build time (numeric/generated.cmake).
file(GLOB SECULAR_NUMERIC_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/handwritten/*.cpp)
add_library(secular_numeric STATIC ${SECULAR_NUMERIC_SOURCES})
target_include_directories(secular_numeric PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(secular_numeric PUBLIC secular_symbolic Eigen3::Eigen
                      SUNDIALS::cvode_shared SUNDIALS::arkode_shared Boost::headers)
target_compile_options(secular_numeric PRIVATE ${SECULAR_WARNINGS})
include(${CMAKE_CURRENT_SOURCE_DIR}/generated.cmake OPTIONAL)

# The generated sources once more, as LTO objects, for bench_integrate only (built when it is):
# linked before secular_numeric, they define every symbol of secular_generated, whose archive
# members are then not pulled in, and the link-time optimiser inlines the generated
# right-hand side into the templated DOP853 stepper (numeric/dop853.h). Nothing else changes:
# secular_generated and its users are compiled as before. GCC only (-flto=auto).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND TARGET secular_generated)
  add_library(secular_generated_lto OBJECT EXCLUDE_FROM_ALL ${SECULAR_GENERATED_SOURCES} ${SECULAR_GENERATED_REGISTRY})
  target_include_directories(secular_generated_lto PUBLIC ${PROJECT_SOURCE_DIR} ${SECULAR_GENERATED_DIR})
  target_compile_options(secular_generated_lto PRIVATE ${SECULAR_WARNINGS} -flto=auto)
endif()
