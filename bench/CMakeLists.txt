# Timings of the engine, kept out of the test suite (GiNaC's time_* convention); bench/run.sh
# builds them in Release and runs them.
foreach(bench_name bench_derive derive_orders)
  add_executable(${bench_name} ${bench_name}.cpp)
  target_link_libraries(${bench_name} PRIVATE secular_symbolic)
  target_compile_options(${bench_name} PRIVATE ${SECULAR_WARNINGS})
  target_compile_definitions(${bench_name} PRIVATE SECULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(bench_derive PRIVATE benchmark::benchmark)
