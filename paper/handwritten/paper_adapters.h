// The paper's equations typed by hand (paper/handwritten/paper_equations.h), each adapted to
// the variables of one generated function (numeric/handwritten.h), for `secular compare`.
#pragma once

#include "numeric/handwritten.h"

#include <span>

namespace secular::handwritten {

// All of them, in the order of the paper.
std::span<const HandwrittenFunction> paper_functions();

}  // namespace secular::handwritten
