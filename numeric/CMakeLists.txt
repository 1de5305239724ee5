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

