// The printers of secular's C++ library: the stages' results (secular/results.h) as the
// `secular` program prints them, byte for byte.
//
//   to_json(const Derivation&).dump(2) + "\n"     `secular derive SPEC --format json`
//   format_text(const Derivation&)                `secular derive SPEC`
//   format_latex(const Derivation&)               `secular derive SPEC --format latex`
//   to_json(const Analysis&), with "name" set to the spec's name, .dump(2) + "\n"
//                                                 `secular analyze SPEC --format json`
//   format_text(const Analysis&, title)           `secular analyze SPEC` (title: the spec's
//                                                 title and name, or its name)
//   format_certification(name, const CertifyOutcome&)   `secular certify SPEC` (secular/stages.h)
//   latex_standalone(title, body)                 a LaTeX document pdflatex compiles on its own
//
// Expressions print in one canonical order (symbolic/algebra/canonical_order.h), whatever the program
// that links the library: the same bytes as the `secular` program's.
#pragma once

#include "symbolic/print/analysis_printers.h"
#include "symbolic/print/printers.h"
