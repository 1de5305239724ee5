// secular's C++ library: everything a program needs to derive, analyse and certify a spec, and
// to print the results as the `secular` program does (docs/library.md; examples/cpp/).
//
//     #include <secular/secular.h>
//
//     find_package(secular 0.1 REQUIRED)
//     target_link_libraries(my_program PRIVATE secular::secular)
//
// The public headers are these five; what they include from the library's folders (installed
// under include/secular/internal/) is not for a program to include by itself.
#pragma once

#include <secular/errors.h>   // the errors thrown and their exit statuses
#include <secular/formats.h>  // the printers (text, LaTeX, JSON)
#include <secular/results.h>  // Derivation, Analysis, CertifyOutcome
#include <secular/stages.h>   // Study, certify()
