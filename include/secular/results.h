// What the stages of secular's C++ library return (secular/stages.h): plain structs of GiNaC
// expressions and numbers, printed by secular/formats.h.
//
//   Derivation       name, amplitude equations dA/dT_k = rhs (equations), corrections, rotor
//                    rates, leading solutions, orders, warnings (symbolic/engine/derivation.h)
//   Analysis         polar form, rotating frame, invariants, fixed points (FixedPoint with its
//                    FixedPointType), tongues, limit cycles, frequency response (symbolic/analysis/analysis.h)
//   PredictedOrder   the order of the certification error the expansion predicts (order, reason)
//   CertifyOutcome   predicted order, numeric::CertifyResult (runs, fitted orders, verdict:
//                    numeric::Certification::certified or not_certified) and the JSON
//                    `secular certify --json` writes (study/certification.h)
//   Spec             the spec as loaded (symbolic/spec/spec.h)
#pragma once

#include "numeric/certify.h"
#include "study/certification.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/analysis/error_order.h"
#include "symbolic/spec/spec.h"
