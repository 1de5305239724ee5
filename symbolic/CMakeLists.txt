# The symbolic core, one folder a stage, each standing only on those before it:
#   algebra/   GiNaC helpers every stage shares (canonical printing order, radicals, the parser,
#              exponential and trigonometric forms, frequencies and their generators)
#   spec/      reading a spec, its claims and a paper's LaTeX source into validated models (with
#              its accelerations solved and its normal modes, the modal form of a spec)
#   engine/    the multiple-scales expansion: spec -> amplitude equations and corrections
#   analysis/  the slow flow: fixed points, stability, tongues, invariants, frequency response
#   print/     text, LaTeX, JSON and the SymPy/Mathematica/Maple exports of the results
#   codegen/   C++ from a spec and its derivation
# The verdicts on a paper's claims stand above the study, in verify/ at the top.
file(GLOB SECULAR_SYMBOLIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(secular_symbolic STATIC ${SECULAR_SYMBOLIC_SOURCES})
target_include_directories(secular_symbolic PUBLIC ${SECULAR_INCLUDE_DIRS})
target_link_libraries(secular_symbolic PUBLIC secular_io secular_ginac Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(secular_symbolic PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_symbolic)
