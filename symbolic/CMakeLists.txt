# The symbolic core: spec loading, multiple-scales expansion, amplitude equations, printers.
file(GLOB SECULAR_SYMBOLIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(secular_symbolic STATIC ${SECULAR_SYMBOLIC_SOURCES})
target_include_directories(secular_symbolic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(secular_symbolic PUBLIC secular_io secular_ginac Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(secular_symbolic PRIVATE ${SECULAR_WARNINGS})
