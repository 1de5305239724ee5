# Timings of the engine, kept out of the test suite (GiNaC's time_* convention); bench/run.sh
# builds them in Release and runs them.
foreach(bench_name bench_derive derive_orders)
  add_executable(${bench_name} ${bench_name}.cpp)
  target_link_libraries(${bench_name} PRIVATE secular_symbolic)
  target_compile_options(${bench_name} PRIVATE ${SECULAR_WARNINGS})
  target_compile_definitions(${bench_name} PRIVATE SECULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(bench_derive PRIVATE benchmark::benchmark)

# The generated code of each system: the model and its printing (codegen::build_model, emit).
add_executable(bench_codegen bench_codegen.cpp)
target_link_libraries(bench_codegen PRIVATE secular_symbolic benchmark::benchmark)
target_compile_options(bench_codegen PRIVATE ${SECULAR_WARNINGS})
target_compile_definitions(bench_codegen PRIVATE SECULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The integrators on the paper's dimer (docs/numerics.md quotes its table), among them the
# tool's default path for generated systems: the generated flow's compiled-in DOP853, whose
# right-hand side is inlined in the generated source (no LTO needed).
add_executable(bench_integrate bench_integrate.cpp)
target_link_libraries(bench_integrate PRIVATE secular_generated benchmark::benchmark)
target_compile_options(bench_integrate PRIVATE ${SECULAR_WARNINGS})
target_compile_definitions(bench_integrate PRIVATE SECULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Generated against hand-written right-hand sides, side by side (docs/codegen.md quotes it).
add_executable(bench_rhs bench_rhs.cpp)
target_link_libraries(bench_rhs PRIVATE secular_generated secular_paper benchmark::benchmark)
target_compile_options(bench_rhs PRIVATE ${SECULAR_WARNINGS})

# The Floquet stability charts, 200 x 200 on one and two threads (docs/figures.md quotes it).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_floquet.cpp)
  add_executable(bench_floquet bench_floquet.cpp)
  target_link_libraries(bench_floquet PRIVATE secular_paper benchmark::benchmark)
  target_compile_options(bench_floquet PRIVATE ${SECULAR_WARNINGS})
endif()

# Issue 26's anchor: taylor, dop853, CVODE and Odeint's rkf78 on the dimer to 1e-8, in process
# and through `secular simulate`, and the free Duffing's energy drift under taylor.
add_executable(bench_anchor bench_anchor.cpp)
target_link_libraries(bench_anchor PRIVATE secular_generated)
target_compile_options(bench_anchor PRIVATE ${SECULAR_WARNINGS})
target_compile_definitions(bench_anchor PRIVATE SECULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
