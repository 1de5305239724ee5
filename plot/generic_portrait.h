// The figure of a spec no driver knows: a phase portrait of its slow flow when it has one
// amplitude and a Hamiltonian (level curves of H in the polar plane), at the parameter values
// of its `certify` section; make_figures (plot/figures.h) falls back on it.
#pragma once

#include "plot/toolkit.h"

#include <string>
#include <vector>

namespace secular::figures::detail {

// Any other spec: a phase portrait when the slow flow has one amplitude and a Hamiltonian.
// Returns false (nothing added) otherwise, with the reason.
bool generic_tasks(const SystemModel& m, std::vector<Task>& tasks, std::string& why_not);

}  // namespace secular::figures::detail
