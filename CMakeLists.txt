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
# libFuzzer targets for the spec and claims loaders (fuzz/, clang only): scripts/fuzz.
option(SECULAR_FUZZ "Build the fuzz targets (needs clang)" OFF)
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
# GiNaC as the libraries take it (secular_ginac): the shared libraries, except for a program that
# sets the property SECULAR_STATIC_GINAC (the `secular` program, cli/CMakeLists.txt), which links
# GiNaC, CLN and GMP statically when their archives are installed (libginac-dev, libcln-dev and
# libgmp-dev ship them). A third of the instructions of a first-order `secular derive` went to the
# dynamic loader binding GiNaC's symbols at start-up.
option(SECULAR_STATIC_GINAC "Link the secular program with GiNaC, CLN and GMP statically when their archives exist" ON)
find_library(SECULAR_GINAC_ARCHIVE NAMES libginac.a)
find_library(SECULAR_CLN_ARCHIVE NAMES libcln.a)
find_library(SECULAR_GMP_ARCHIVE NAMES libgmp.a)
add_library(secular_ginac INTERFACE)
if(SECULAR_STATIC_GINAC AND SECULAR_GINAC_ARCHIVE AND SECULAR_CLN_ARCHIVE AND SECULAR_GMP_ARCHIVE)
  target_include_directories(secular_ginac INTERFACE $<TARGET_PROPERTY:PkgConfig::GINAC,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_options(secular_ginac INTERFACE $<TARGET_PROPERTY:PkgConfig::GINAC,INTERFACE_COMPILE_OPTIONS>)
  # Whole, and first on the command line (link options precede the objects): GiNaC's static
  # initialisers (its classes' registrations) then run before ours, as they do when libginac.so
  # is loaded first; symbolic/algebra/canonical_order.cpp installs its print methods into those
  # registrations before main().
  target_link_options(secular_ginac INTERFACE
    "$<$<BOOL:$<TARGET_PROPERTY:SECULAR_STATIC_GINAC>>:LINKER:--whole-archive,${SECULAR_GINAC_ARCHIVE},--no-whole-archive>")
  target_link_libraries(secular_ginac INTERFACE
    "$<IF:$<BOOL:$<TARGET_PROPERTY:SECULAR_STATIC_GINAC>>,${SECULAR_CLN_ARCHIVE};${SECULAR_GMP_ARCHIVE},PkgConfig::GINAC>")
else()
  target_link_libraries(secular_ginac INTERFACE PkgConfig::GINAC)
endif()
# Exported with the libraries that link it (cmake/secular_install.cmake): an installed program
# takes the shared libraries unless it sets SECULAR_STATIC_GINAC too.
include(${PROJECT_SOURCE_DIR}/cmake/secular_install.cmake)
set_target_properties(secular_ginac PROPERTIES EXPORT_NAME ginac)
install(TARGETS secular_ginac EXPORT secularTargets)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)

find_package(Boost 1.74 REQUIRED)
# SHA-256 (libcrypto's EVP) for the cache of compiled code: io/digest.h.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

# The Python module (python/, `import secular`) is built when pybind11 is installed
# (python3-pybind11, python3-dev). Debian's python3 comes first: python3-sympy and
# python3-pybind11 install into it, and a python3 earlier on PATH (pyenv, a venv) may have
# neither.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
# AUTO (not a cached ON/OFF) so that a build folder configured before pybind11 was installed
# picks the module up on its next configure.
set(SECULAR_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 is found), ON or OFF")
if(SECULAR_PYTHON STREQUAL "AUTO")
  set(SECULAR_PYTHON_MODULE ${pybind11_FOUND})
elseif(SECULAR_PYTHON AND NOT pybind11_FOUND)
  message(WARNING "SECULAR_PYTHON is ON but pybind11 was not found: no Python module")
  set(SECULAR_PYTHON_MODULE OFF)
else()
  set(SECULAR_PYTHON_MODULE ${SECULAR_PYTHON})
endif()
if(SECULAR_PYTHON_MODULE)
  # The extension links the static libraries below into a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# MPI (OpenMPI from Debian: libopenmpi-dev, openmpi-bin) spreads the grid commands over the
# ranks of `mpirun -n N` (parallel/cluster.h). AUTO: where it is found; the build without it
# runs the grids on the local cores.
set(SECULAR_MPI AUTO CACHE STRING "Build with MPI: AUTO (when found), ON or OFF")
set(SECULAR_MPI_FOUND OFF)
if(NOT SECULAR_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(SECULAR_MPI_FOUND ON)
  elseif(SECULAR_MPI STREQUAL "ON")
    message(FATAL_ERROR "SECULAR_MPI is ON but MPI was not found (apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()
message(STATUS "secular: MPI ${SECULAR_MPI_FOUND}")

# The tool's version, for --version, reports and the cache key of compiled code.
add_compile_definitions(SECULAR_VERSION="${PROJECT_VERSION}")
# The build's read-only cache of compiled code for derivations/ (tools/precompile_tool.cpp).
set(SECULAR_PREBUILT_CACHE ${CMAKE_BINARY_DIR}/jit-cache)

add_subdirectory(io)
add_subdirectory(parallel)
add_subdirectory(symbolic)
add_subdirectory(numeric)
add_subdirectory(plot)
add_subdirectory(study)
add_subdirectory(verify)
# The public face and the installed package (find_package(secular): secular::secular).
add_subdirectory(include)
add_subdirectory(paper)
add_subdirectory(tools)
add_subdirectory(cli)
if(SECULAR_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SECULAR_PYTHON_MODULE)
  add_subdirectory(python)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
