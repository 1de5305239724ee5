# The study: one loaded spec handed to every stage (derivation, analysis, compiled code,
# certification). Stands on the symbolic and numeric modules and the plotting toolkit (plot/);
# the CLI stands on it.
file(GLOB SECULAR_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(secular_study STATIC ${SECULAR_STUDY_SOURCES})
target_include_directories(secular_study PUBLIC ${SECULAR_INCLUDE_DIRS})
target_link_libraries(secular_study PUBLIC secular_symbolic secular_numeric secular_plot secular_parallel)
target_compile_options(secular_study PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_study)
