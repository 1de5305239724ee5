# The plotting toolkit (secular_plot): the gnuplot driver (data tables, scripts, rendering), level
# curves and phase portraits, the figure records and their index (figures.json), and the face a
# figure driver draws its panels with (plot/toolkit.h). It stands on the numeric module and
# below; the study, the paper's figure drivers and the commands stand on it.
file(GLOB SECULAR_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(secular_plot STATIC ${SECULAR_PLOT_SOURCES})
target_include_directories(secular_plot PUBLIC ${SECULAR_INCLUDE_DIRS})
target_link_libraries(secular_plot PUBLIC secular_numeric secular_symbolic secular_parallel secular_io)
target_compile_options(secular_plot PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_plot)
