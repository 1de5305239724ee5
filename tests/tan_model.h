// A code model built by hand with an operation that has no Taylor recurrence (tan: no spec may
// use it today): the full flow u'' = -eps tan(u), and a slow flow a' = -eps a, which has every
// recurrence. The Taylor tests (test_taylor.cpp, test_floquet_taylor.cpp) check what the
// generator refuses on it and why.
#pragma once

#include "symbolic/codegen/codegen.h"

#include <ginac/ginac.h>

namespace secular::test {

inline codegen::Model tan_model() {
    codegen::Model m;
    m.name = "refusal";
    m.parameter_names = {"eps"};
    m.parameters = {GiNaC::realsymbol("eps")};
    codegen::Flow full, slow;
    full.name = "full";
    full.time_name = "t";
    full.state_names = {"u", "diff(u,t)"};
    full.kinds = {codegen::Kind::coordinate, codegen::Kind::velocity};
    full.state = {GiNaC::realsymbol("u"), GiNaC::realsymbol("du")};
    full.rhs = {full.state[1], -GiNaC::tan(full.state[0]) * m.parameters[0]};
    slow.name = "slow";
    slow.time_name = "t";
    slow.state_names = {"Re(A)"};
    slow.kinds = {codegen::Kind::amplitude_re};
    slow.state = {GiNaC::realsymbol("a")};
    slow.rhs = {-slow.state[0] * m.parameters[0]};
    m.flows = {full, slow};
    return m;
}

}  // namespace secular::test
