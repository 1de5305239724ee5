# The grid runner (parallel/grid.h): every map of parameter or initial-state space computes
# its points through it, on the local cores (threads) and, where MPI is built in, across ranks.
file(GLOB SECULAR_PARALLEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(Threads REQUIRED)
add_library(secular_parallel STATIC ${SECULAR_PARALLEL_SOURCES})
target_include_directories(secular_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(secular_parallel PUBLIC secular_io Threads::Threads)
target_compile_options(secular_parallel PRIVATE ${SECULAR_WARNINGS})
