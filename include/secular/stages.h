// The calls of secular's C++ library: a spec loaded once as a Study, then each stage asked of it.
//
//     #include <secular/secular.h>
//
//     const secular::Study study = secular::Study::load("duffing.yaml");   // throws InputError
//     const secular::Derivation& d = study.derivation();   // the amplitude equations
//     const secular::Analysis& a = study.analysis();       // polar form, fixed points, tongues
//     const secular::CertifyOutcome c = secular::certify(study);  // needs the spec's certify: section
//
// What this header promises (the rest of what it brings in may change between versions):
//
//   Study::load(path, StudyOptions) / Study::from_spec(Spec, StudyOptions)   one loaded study
//   Study::spec(), name(), file()                   the spec as read and validated
//   Study::derivation(), analysis(), predicted_order()   each computed once, on first use
//   Study::compiled()                               the spec's generated code, compiled at run
//                                                   time (a C++ compiler on PATH or $SECULAR_CXX)
//   certify(study, CertifyOptions) -> CertifyOutcome    the amplitude equations against the full ones
//   load_spec(path), parse_spec(text, file)         a spec without a study
//   secular::version                                the library's version
//
// A Study's copies share one state; a Study is not meant to be used from several threads at once.
#pragma once

#include "study/certification.h"
#include "study/study.h"
#include "symbolic/spec/spec.h"
