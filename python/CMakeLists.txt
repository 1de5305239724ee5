# `import secular`: a pybind11 extension (_secular) over the library the CLI uses
# (study/), and a small pure-Python package around it that turns expressions into SymPy
# objects (through the sympy printer of symbolic/print/export_printers.h) and time series into
# numpy arrays when numpy is installed. Both land in build/python/secular/, so that
# PYTHONPATH=build/python makes `import secular` work from the build tree.
set(SECULAR_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/secular)
# NO_EXTRAS: without pybind11's link-time optimisation. With it (GCC 12) the engine's own
# self-check caught a wrong result (conjugate symmetry fails for dA/dT1 on every spec) that
# the CLI, built from the same static libraries without LTO, does not show.
pybind11_add_module(_secular MODULE NO_EXTRAS _secular.cpp)
target_link_libraries(_secular PRIVATE secular_study)
target_compile_options(_secular PRIVATE ${SECULAR_WARNINGS})
# Default visibility, not pybind11's hidden: a GiNaC class's vtable and type_info that
# _secular.cpp emits (inline, weak) would be hidden in the whole module, a copy apart from
# libginac's. GiNaC seeds its hashes with the address of the type's name, so objects made in the
# module and in libginac hashed apart and the engine's maps keyed by expressions missed their
# symbols: the conjugate-symmetry self-check failed on every spec once _secular.cpp evaluated
# expressions itself (the response's backbone), as it did with LTO before.
set_target_properties(_secular PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SECULAR_PYTHON_DIR}
                      CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)

# The wrapper package, copied next to the extension at build time (edits are picked up).
add_custom_command(OUTPUT ${SECULAR_PYTHON_DIR}/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/secular/__init__.py ${SECULAR_PYTHON_DIR}/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/secular/__init__.py
                   COMMENT "Copying the secular Python package into ${SECULAR_PYTHON_DIR}"
                   VERBATIM)
add_custom_target(secular_python ALL DEPENDS _secular ${SECULAR_PYTHON_DIR}/__init__.py)
