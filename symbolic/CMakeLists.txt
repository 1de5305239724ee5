# The symbolic core: spec loading, multiple-scales expansion, amplitude equations, printers.
# verify/: the verdicts on a paper's claims (`secular verify`), one file per family of claim kinds.
file(GLOB SECULAR_SYMBOLIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/verify/*.cpp)
add_library(secular_symbolic STATIC ${SECULAR_SYMBOLIC_SOURCES})
target_include_directories(secular_symbolic PUBLIC ${SECULAR_INCLUDE_DIRS})
target_link_libraries(secular_symbolic PUBLIC secular_io secular_ginac Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(secular_symbolic PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_symbolic)
