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
