// Option values shared by the subcommands: a finite number, NAME=VALUE assignments. Each
// bad value is an InputError naming the option (exit 2).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace secular::cli {

// The whole text as a finite double (no NaN, no infinity, nothing left over).
double finite_number(const std::string& text, const std::string& option);

// A seed of a random direction: a whole number from 0 to 2^64 - 1, digits only.
std::uint64_t seed_number(const std::string& text, const std::string& option);

// NAME=VALUE items (--set mu=0.1) as a map; `option` names them in messages ("--set").
std::map<std::string, double> assignments(const std::vector<std::string>& items, const std::string& option);

}  // namespace secular::cli
