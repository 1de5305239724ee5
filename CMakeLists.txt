cmake_minimum_required(VERSION 3.22)
project(secular VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SECULAR_WERROR "Treat warnings as errors" OFF)
set(SECULAR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)
# GCC 12 reports a false -Wrestrict on `"literal" + std::string` at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND SECULAR_WARNINGS -Wno-restrict)
endif()
if(SECULAR_WERROR)
  list(APPEND SECULAR_WARNINGS -Werror)
endif()

# Dependencies: all from Debian packages (see scripts/deps).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8 cln>=1.3)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)

find_package(Boost 1.74 REQUIRED)

# The tool's version, for --version, reports and the cache key of compiled code.
add_compile_definitions(SECULAR_VERSION="${PROJECT_VERSION}")
# The build's read-only cache of compiled code for derivations/ (cli/precompile_tool.cpp).
set(SECULAR_PREBUILT_CACHE ${CMAKE_BINARY_DIR}/jit-cache)

add_subdirectory(symbolic)
add_subdirectory(numeric)
add_subdirectory(study)
add_subdirectory(paper)
add_subdirectory(cli)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
