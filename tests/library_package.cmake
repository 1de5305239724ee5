# The installed package end to end (docs/library.md): installs this build into a fresh prefix,
# configures and builds examples/cpp against that prefix alone (find_package(secular)), and
# compares what its program prints with what `secular` prints:
#   - the derivation of each of SPECS, byte for byte with `secular derive SPEC --format json`
#     (but for the time each order took);
#   - the analysis of the first, byte for byte with `secular analyze SPEC --format json`;
#   - the certification of CERTIFY_SPEC: the same verdict and fitted orders as `secular certify`.
# The example must take nothing from the tree: no include directory of the sources or the
# build on its compile lines, no library of the build on its link line.
#
#   cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DWORK=... -DSECULAR=... -DSPECS=a;b -DCERTIFY_SPEC=...
#         [-DCXX=...] [-DLAUNCHER=...] [-DBUILD_TYPE=...] [-DCXX_FLAGS=...] [-DLINKER_FLAGS=...]
#         -P tests/library_package.cmake
# The example is compiled and linked as the build was (its type and flags: a sanitized build's
# libraries need the sanitizers' run time in the program that links them, scripts/sanitize).
foreach(v SOURCE_DIR BUILD_DIR WORK SECULAR SPECS CERTIFY_SPEC)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "library_package: -D${v}=... missing")
  endif()
endforeach()

# A macro, not a function: `out` is the caller's.
macro(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "library_package: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
endmacro()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/secular/secular.h lib/cmake/secular/secularConfig.cmake lib/cmake/secular/secularConfigVersion.cmake
          lib/cmake/secular/secularTargets.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "library_package: the install has no ${f}")
  endif()
endforeach()

if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/cpp -B ${WORK}/example -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
if(CXX)
  list(APPEND configure -DCMAKE_CXX_COMPILER=${CXX})
endif()
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring examples/cpp" ${configure})
run("building examples/cpp" ${CMAKE_COMMAND} --build ${WORK}/example)

file(READ ${WORK}/example/compile_commands.json commands)
file(GLOB_RECURSE link_files ${WORK}/example/CMakeFiles/*/link.txt)
set(links "")
foreach(f IN LISTS link_files)
  file(READ ${f} text)
  string(APPEND links "${text}")
endforeach()
# WORK (the prefix among it) may lie inside the build: its paths are set aside first.
string(REPLACE "${WORK}" "<work>" commands "${commands}")
string(REPLACE "${WORK}" "<work>" links "${links}")
foreach(dir ${SOURCE_DIR} ${BUILD_DIR})
  foreach(flag "-I${dir}" "-isystem ${dir}")
    string(FIND "${commands}" "${flag}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "library_package: the example compiles with ${flag}...: it must take only the installed headers")
    endif()
  endforeach()
endforeach()
string(REGEX MATCH "${BUILD_DIR}/[a-z]+/libsecular_[a-z]+\\.a" from_build "${links}")
if(from_build)
  message(FATAL_ERROR "library_package: the example links ${from_build}: it must take only the installed libraries")
endif()

set(example ${WORK}/example/use_secular)
# Byte for byte but for the time each order took ("seconds": ..., different on every run,
# as tests/test_reproducible.cpp sets them aside).
function(compare label expected actual)
  string(REGEX REPLACE "\"seconds\": [-+.0-9eE]+" "\"seconds\": <time>" expected "${expected}")
  string(REGEX REPLACE "\"seconds\": [-+.0-9eE]+" "\"seconds\": <time>" actual "${actual}")
  if(NOT expected STREQUAL actual)
    file(WRITE ${WORK}/expected.txt "${expected}")
    file(WRITE ${WORK}/actual.txt "${actual}")
    message(FATAL_ERROR "library_package: ${label} differs from secular's (diff ${WORK}/expected.txt ${WORK}/actual.txt)")
  endif()
endfunction()

list(GET SPECS 0 first)
foreach(spec IN LISTS SPECS)
  run("secular derive ${spec}" ${SECULAR} derive ${spec} --format json)
  set(expected "${out}")
  if(NOT expected MATCHES "\"amplitude_equations\"")
    message(FATAL_ERROR "library_package: secular derive ${spec} --format json printed no derivation:\n${expected}")
  endif()
  run("use_secular ${spec}" ${example} ${spec})
  compare("the derivation of ${spec}" "${expected}" "${out}")
endforeach()
run("secular analyze ${first}" ${SECULAR} analyze ${first} --format json)
set(expected "${out}")
run("use_secular ${first} analyze" ${example} ${first} analyze)
compare("the analysis of ${first}" "${expected}" "${out}")

# The certification's table has the runs' wall times: the verdict and the fitted orders only.
run("secular certify ${CERTIFY_SPEC}" ${SECULAR} certify ${CERTIFY_SPEC})
string(REGEX MATCHALL "\n  (fitted order|largest error|verdict)[^\n]*" expected "${out}")
run("use_secular ${CERTIFY_SPEC} certify" ${example} ${CERTIFY_SPEC} certify)
string(REGEX MATCHALL "\n  (fitted order|largest error|verdict)[^\n]*" actual "${out}")
if(NOT expected MATCHES "verdict: certified")
  message(FATAL_ERROR "library_package: secular does not certify ${CERTIFY_SPEC}:${expected}")
endif()
compare("the certification of ${CERTIFY_SPEC}" "${expected}" "${actual}")
list(LENGTH SPECS n)
message(STATUS "library_package: ${n} derivations, 1 analysis and 1 certification as secular's")
