# The grid runner (parallel/grid.h): every map of parameter or initial-state space computes
# its points through it, on the local cores (threads) and, where MPI is built in, across ranks
# (parallel/cluster.h).
file(GLOB SECULAR_PARALLEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(Threads REQUIRED)
add_library(secular_parallel STATIC ${SECULAR_PARALLEL_SOURCES})
target_include_directories(secular_parallel PUBLIC ${SECULAR_INCLUDE_DIRS})
target_link_libraries(secular_parallel PUBLIC secular_io Threads::Threads)
target_compile_options(secular_parallel PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_parallel)
if(SECULAR_MPI_FOUND)
  # Only cluster.cpp includes mpi.h; the rest of the project never sees MPI.
  target_link_libraries(secular_parallel PRIVATE MPI::MPI_CXX)
  target_compile_definitions(secular_parallel PRIVATE SECULAR_HAVE_MPI=1)
endif()
