// Joining words and printing numbers: the two text jobs every floor has (messages, reports,
// gnuplot scripts). Written once here, on the ground floor, so that a list or a number reads
// the same in every output; it was written seven and eight times before.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace secular::text {

// The items with `separator` between them. The separator is only written once something has
// been written (an empty first item adds nothing): the rule of every copy this replaces, kept
// so that no message changes.
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");

// v with `digits` significant digits, as an ostream prints it by default (printf's %.*g):
// 0.1, 1e-07, 12345.7, inf, nan.
std::string number(double v, int digits = 6);

// As number, but every non-finite value is "nan": gnuplot reads nan as a missing point and
// knows neither inf nor -nan.
std::string finite_number(double v, int digits = 6);

}  // namespace secular::text
