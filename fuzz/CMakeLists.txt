# Fuzz targets for the two loaders (libFuzzer, clang only; scripts/fuzz builds and runs them in
# build-fuzz/). Off by default: not part of the normal build, the tests or CI.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SECULAR_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Instrumented for coverage and checked by ASan and UBSan; a UBSan report aborts, so that
# libFuzzer keeps the input.
set(SECULAR_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

# Only the sources the loaders are made of, instrumented: the whole of symbolic/ would take
# ten times as long to build for code the targets never reach. A loader that comes to need
# another file fails to link here, which says which one to add.
add_library(secular_fuzz_loaders STATIC
  ${PROJECT_SOURCE_DIR}/symbolic/spec.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/spec_loader.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/yaml_source.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/claims.cpp)
target_include_directories(secular_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(secular_fuzz_loaders PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt)
target_compile_options(secular_fuzz_loaders PRIVATE ${SECULAR_WARNINGS} ${SECULAR_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(secular_fuzz_loaders PUBLIC -fsanitize=address,undefined)

foreach(target fuzz_spec fuzz_claims)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE secular_fuzz_loaders)
  target_compile_options(${target} PRIVATE ${SECULAR_WARNINGS} ${SECULAR_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# fuzz_inject: spec text on its way into generated code (C++, gnuplot, SymPy, Mathematica,
# Maple). The units that write that text, and the few codegen.cpp links to, instrumented; the
# names go through the spec loader (secular_fuzz_loaders); the target builds its model by hand (the derivation engine is not needed, and not all of it
# compiles with Debian's clang 14).
add_library(secular_fuzz_inject_units STATIC
  ${PROJECT_SOURCE_DIR}/symbolic/codegen.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/export_printers.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/canonical_order.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/polar.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/potential.cpp
  ${PROJECT_SOURCE_DIR}/symbolic/slow_flow.cpp
  ${PROJECT_SOURCE_DIR}/plot/gnuplot.cpp)
target_include_directories(secular_fuzz_inject_units PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(secular_fuzz_inject_units PUBLIC secular_fuzz_loaders secular_io)
target_compile_options(secular_fuzz_inject_units PRIVATE ${SECULAR_WARNINGS} ${SECULAR_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(secular_fuzz_inject_units PUBLIC -fsanitize=address,undefined)
add_executable(fuzz_inject fuzz_inject.cpp)
target_link_libraries(fuzz_inject PRIVATE secular_fuzz_inject_units)
target_compile_definitions(fuzz_inject PRIVATE SECULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(fuzz_inject PRIVATE ${SECULAR_WARNINGS} ${SECULAR_FUZZ_FLAGS} -fsanitize=fuzzer)
target_link_options(fuzz_inject PRIVATE -fsanitize=fuzzer)
