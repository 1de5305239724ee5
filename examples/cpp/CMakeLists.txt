# An example of secular's C++ library used from outside its build: only the installed package
# (docs/library.md).
#
#   cmake --install build --prefix /opt/secular            # in secular's own tree
#   cmake -S examples/cpp -B example -DCMAKE_PREFIX_PATH=/opt/secular
#   cmake --build example && example/use_secular derivations/parametric_duffing.yaml
#
# tests/library_package.cmake builds and runs it against a fresh install.
cmake_minimum_required(VERSION 3.22)
project(use_secular LANGUAGES CXX)

find_package(secular 0.1 REQUIRED)

add_executable(use_secular use_secular.cpp)
# C++20 and every include directory, library and dependency come with the target.
target_link_libraries(use_secular PRIVATE secular::secular)
