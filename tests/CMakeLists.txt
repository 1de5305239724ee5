# One GoogleTest executable per tests/test_*.cpp, so that a test file that does not
# compile (work in progress elsewhere) does not hide the others' results.
include(GoogleTest)

# Each build tree's tests have their own temporary folder (TMPDIR, which temp_directory_path()
# and mkstemp honour): two suites running at once on one machine (build/ and build-asan/, say)
# do not meet in /tmp through the tests' fixed file names.
set(SECULAR_TEST_TMP ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${SECULAR_TEST_TMP})
set(SECULAR_TEST_ENV "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache;TMPDIR=${SECULAR_TEST_TMP}")

# Tests by layer: each test links the libraries of the folders its #include lines name (and
# those of the tests/*.h it includes), nothing above them. A test of symbolic/ links
# secular_symbolic alone, so the day symbolic/ needs numeric/, that test fails to link. The
# layers, from the bottom: io, parallel, symbolic, numeric, plot, study, verify, paper (each links the ones
# below it that it uses, */CMakeLists.txt). The CLI's object library (cli/) holds main(): no
# test links it; the tests of the command line run the built program (SECULAR_EXE below).
set(SECULAR_TEST_LAYERS io parallel symbolic numeric plot study verify paper)
# An included folder that is no layer above (a new stage not yet in the list): the top
# library, which links every stage, so that a new test links before it is placed.
set(SECULAR_TEST_DEFAULT_LAYER secular_paper)
# The table of tests that need another layer than their #includes say, as
# set(SECULAR_TEST_LAYER_<test_name> <libraries>): none today.

# The folders of the project that `file` includes ("symbolic/spec/spec.h": symbolic), with those of
# the tests/ headers it includes.
function(secular_included_folders file out)
  set(folders "")
  set(pending ${file})
  set(seen "")
  while(pending)
    list(POP_FRONT pending current)
    list(APPEND seen ${current})
    file(STRINGS ${current} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" included "${line}")
      if(included MATCHES "^([A-Za-z0-9_]+)/")
        list(APPEND folders ${CMAKE_MATCH_1})
      elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${included} AND NOT ${CMAKE_CURRENT_SOURCE_DIR}/${included} IN_LIST seen)
        list(APPEND pending ${CMAKE_CURRENT_SOURCE_DIR}/${included})
      endif()
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES folders)
  set(${out} ${folders} PARENT_SCOPE)
  # A test that starts including another folder is placed again at the next build.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${seen})
endfunction()

file(GLOB SECULAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source IN LISTS SECULAR_TEST_SOURCES)
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  if(DEFINED SECULAR_TEST_LAYER_${test_name})
    set(test_layers ${SECULAR_TEST_LAYER_${test_name}})
  else()
    secular_included_folders(${test_source} test_folders)
    set(test_layers "")
    foreach(folder IN LISTS test_folders)
      if(folder IN_LIST SECULAR_TEST_LAYERS)
        list(APPEND test_layers secular_${folder})
      elseif(NOT folder STREQUAL "gtest")
        list(APPEND test_layers ${SECULAR_TEST_DEFAULT_LAYER})
      endif()
    endforeach()
  endif()
  # For the report of who links what (cmake -DSECULAR_TEST_LAYER_REPORT=ON).
  if(SECULAR_TEST_LAYER_REPORT)
    message(STATUS "test layer: ${test_name}: ${test_layers}")
  endif()
  target_link_libraries(${test_name} PRIVATE ${test_layers} GTest::gtest_main)
  target_compile_options(${test_name} PRIVATE ${SECULAR_WARNINGS})
  # Tests read derivations/ and tests/specs/ from the source tree.
  target_compile_definitions(${test_name} PRIVATE SECULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Generated code compiled at run time (numeric/jit/) is cached in the build tree, not in the
  # user's ~/.cache: the tests share it, and a second ctest run reuses it. One variable per
  # property: gtest_discover_tests splits a list value (so not SECULAR_TEST_ENV here).
  gtest_discover_tests(${test_name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache"
                                  ENVIRONMENT_MODIFICATION "TMPDIR=set:${SECULAR_TEST_TMP}")
endforeach()

# test_cli runs the built executable end to end.
if(TARGET test_cli)
  target_compile_definitions(test_cli PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>")
  add_dependencies(test_cli secular)
endif()

# test_reproducible compares the printed output with golden files, across runs, and with the
# layout probe's (cli/CMakeLists.txt).
if(TARGET test_reproducible)
  target_compile_definitions(test_reproducible PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>"
                             SECULAR_PROBE_EXE="$<TARGET_FILE:secular_layout_probe>")
  add_dependencies(test_reproducible secular secular_layout_probe)
endif()

# test_trust_faults runs `secular` end to end (stdout on a full disk, signals, figures' index
# and data), and its layout probe (the same bytes from another layout).
if(TARGET test_trust_faults)
  target_compile_definitions(test_trust_faults PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>"
                             SECULAR_PROBE_EXE="$<TARGET_FILE:secular_layout_probe>")
  add_dependencies(test_trust_faults secular secular_layout_probe)
endif()

# test_verify and test_tex_labels also run `secular verify` end to end (exit statuses, reports);
# test_trust_cache runs `secular certify` on planted, damaged and shared caches; test_trust_certify
# runs `secular certify` (its options, exit statuses).
foreach(test_name test_verify test_command_style test_tex_labels test_outputs test_trust_cache test_trust_certify test_handwritten
                  test_trust_inputs test_trust_inject test_functions test_sweeps test_figures_journal test_messages test_taylor
                  test_atlas test_basins test_continuation2 test_response_map)
  if(TARGET ${test_name})
    target_compile_definitions(${test_name} PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>")
    add_dependencies(${test_name} secular)
  endif()
endforeach()

# The numeric module's tests (integrators, envelopes, simulate end to end).
foreach(test_name test_integrator test_envelope test_simulate test_figures test_floquet test_trust_inject test_figures_journal test_taylor)
  if(TARGET ${test_name})
    target_link_libraries(${test_name} PRIVATE secular_numeric)
  endif()
endforeach()
if(TARGET test_simulate)
  target_compile_definitions(test_simulate PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>")
  add_dependencies(test_simulate secular)
endif()

# The build-time generated systems (numeric/generated.cmake): a test of the generator, and
# fixtures for the tests of certification, comparison and the integrators.
foreach(test_name test_codegen test_compare test_certify test_integrator test_taylor)
  if(TARGET ${test_name})
    target_link_libraries(${test_name} PRIVATE secular_generated)
  endif()
endforeach()
if(TARGET test_compare)
  target_compile_definitions(test_compare PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>")
  add_dependencies(test_compare secular)
endif()

# test_response runs `secular response --full` end to end and writes its figure in the build tree.
if(TARGET test_response)
  target_compile_definitions(test_response PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>" SECULAR_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(test_response secular)
endif()

# The SymPy, Mathematica and Maple output and the standalone LaTeX (tests/python/test_formats.py),
# and `import secular` (tests/python/test_module.py), run with the build's Python (Debian's
# python3, where python3-sympy is). Exit status 77: sympy or pdflatex missing, the test is skipped.
if(Python_EXECUTABLE)
  foreach(check sympy golden latex)
    add_test(NAME export_${check}
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_formats.py ${check} $<TARGET_FILE:secular>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(export_${check} PROPERTIES SKIP_RETURN_CODE 77
                         ENVIRONMENT "${SECULAR_TEST_ENV}")
  endforeach()
  if(TARGET secular_python)
    add_test(NAME python_module
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py $<TARGET_FILE:secular>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_module PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;${SECULAR_TEST_ENV}")
    # Threads and Ctrl-C in the module (issue 21: N25, N27).
    add_test(NAME python_trust
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_trust.py
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_trust PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;${SECULAR_TEST_ENV}")
    # bench/oscilate_inprocess.py still runs (secular's side, one run of two cases; OSCILATE is
    # not part of the suite: OSCILATE_SRC emptied).
    add_test(NAME bench_inprocess_smoke
             COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/oscilate_inprocess.py --build=${CMAKE_BINARY_DIR}
                     --repeats=1 --cases=free1,free3
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(bench_inprocess_smoke PROPERTIES
                         ENVIRONMENT "OSCILATE_SRC=;${SECULAR_TEST_ENV}"
                         PASS_REGULAR_EXPRESSION "free Duffing, order 3 +[0-9.]+ \\[")
  endif()
endif()

# test_hard_forcing runs certify, derive and floquet end to end on the hard-forced specs.
if(TARGET test_hard_forcing)
  target_compile_definitions(test_hard_forcing PRIVATE SECULAR_EXE="$<TARGET_FILE:secular>")
  add_dependencies(test_hard_forcing secular)
endif()

# docs/commands.md is the tool's --help of every command (scripts/commands-doc): out of date
# when an option was added or reworded without the document being made again.
if(Python_EXECUTABLE)
  add_test(NAME commands_doc
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/commands-doc --check $<TARGET_FILE:secular>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
# Every grid command gives the same output on one thread, on two and under
# `mpirun -n 2` (tests/grid_workers.py; skipped, status 77, where mpirun is missing). One line
# a command: NAME|ARGUMENTS, {out} the run's own output folder.
set(SECULAR_GRID_COMMANDS
  "floquet|floquet derivations/parametric_duffing.yaml --x delta1:-1.5:1.5 --y eps:0:0.3 --grid 41 --no-render -o {out}"
  "floquet_taylor|floquet derivations/dimer_sliding.yaml --x eta:-1:1 --y eps:0.01:0.5 --about diff(x,tau)=1 --grid 21 --method taylor --no-render -o {out}"
  "certify|certify derivations/parametric_duffing.yaml --eps 0.08,0.04,0.02,0.01 --json {out}/certify.json"
  "atlas|atlas tests/specs/textbook/forced_duffing_hysteresis.yaml --x sigma:-1:3:9 --y eps:0.02:0.2:5 --no-render -o {out}"
  "basins|basins tests/specs/textbook/forced_duffing_hysteresis.yaml --set sigma=0.6 --x u:-2:2:8 --y diff(u,t):-2:2:8 --no-render -o {out}"
  "response|response tests/specs/textbook/forced_duffing_hysteresis.yaml --parameter sigma --range -1:3 --eps 0.05 --full --points 10 --over k:0.1:0.5:4 --no-render -o {out}"
)
if(Python_EXECUTABLE)
  foreach(entry IN LISTS SECULAR_GRID_COMMANDS)
    string(FIND "${entry}" "|" bar)
    string(SUBSTRING "${entry}" 0 ${bar} grid_name)
    math(EXPR bar "${bar} + 1")
    string(SUBSTRING "${entry}" ${bar} -1 grid_arguments)
    add_test(NAME grid_workers_${grid_name}
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grid_workers.py $<TARGET_FILE:secular> "${grid_arguments}"
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(grid_workers_${grid_name} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${SECULAR_TEST_ENV}")
  endforeach()
  # A point that fails under MPI: its rank and index named, exit status 3 from every rank.
  add_test(NAME grid_workers_failing_point
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grid_workers.py $<TARGET_FILE:secular> --fail
                   "certify tests/specs/grid/escaping_duffing.yaml"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(grid_workers_failing_point PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${SECULAR_TEST_ENV}")
endif()
# A grid stopped by SIGINT (to mpirun under MPI) writes no JSON and stops within seconds.
if(Python_EXECUTABLE)
  add_test(NAME grid_workers_interrupted
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grid_workers.py $<TARGET_FILE:secular> --interrupt
                   "floquet derivations/dimer_sliding.yaml --x eta:-1:1 --y eps:0.01:0.5 --grid 600 --no-render -o {out}"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(grid_workers_interrupted PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${SECULAR_TEST_ENV}")
  add_test(NAME grid_workers_response_interrupted
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grid_workers.py $<TARGET_FILE:secular> --interrupt
                   "response tests/specs/textbook/forced_duffing_hysteresis.yaml --parameter sigma --range -1:3 --full --points 40 --over k:0.02:0.8:48 --no-render -o {out}"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(grid_workers_response_interrupted PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${SECULAR_TEST_ENV}")
endif()
# Under mpirun every rank reads the spec: a rank that read another text stops the run (exit 3).
if(Python_EXECUTABLE)
  add_test(NAME grid_workers_spec_mismatch
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grid_workers.py $<TARGET_FILE:secular> --spec-mismatch
                   derivations/parametric_duffing.yaml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(grid_workers_spec_mismatch PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${SECULAR_TEST_ENV}")
endif()

# The installed package (docs/library.md): an install of this build into a fresh prefix, the
# example examples/cpp built against it alone, its derivations byte for byte those of
# `secular derive --format json` (tests/library_package.cmake). Installing is a copy of what
# the build made; the example is one file (compiled through the build's launcher, ccache).
add_test(NAME library_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK=${SECULAR_TEST_TMP}/library_package -DSECULAR=$<TARGET_FILE:secular>
                 "-DSPECS=derivations/parametric_duffing.yaml;tests/specs/textbook/forced_duffing.yaml;tests/specs/textbook/internal_resonance.yaml"
                 -DCERTIFY_SPEC=derivations/parametric_duffing.yaml
                 -DCXX=${CMAKE_CXX_COMPILER} "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/library_package.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(library_package PROPERTIES ENVIRONMENT "${SECULAR_TEST_ENV}")
