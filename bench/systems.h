// The systems the benchmarks time, relative to the source tree, and what another tool takes on
// the same systems, printed for comparison: OSCILATE as bench/oscilate_inprocess.py measured it
// on this machine (bench/oscilate_inprocess.txt), or nothing measured.
#pragma once

#include <array>
#include <string_view>

namespace secular::bench {

struct System {
    std::string_view name;
    std::string_view spec;       // relative to SECULAR_SOURCE_DIR
    std::string_view reference;  // what another tool takes, or empty
};

inline constexpr std::array<System, 8> systems{{
    {"parametric_duffing", "derivations/parametric_duffing.yaml", ""},
    {"dimer_well", "derivations/dimer_well.yaml", ""},
    {"dimer_sliding", "derivations/dimer_sliding.yaml", ""},
    {"parametric_duffing_third_order", "tests/specs/textbook/parametric_duffing_third_order.yaml",
     "OSCILATE 1.0.6: 55 to 57 s on the Mathieu-Duffing in its setup (bench/specs/mathieu_duffing_third_order.yaml)"},
    {"duffing_fifth_order", "tests/specs/textbook/duffing_fifth_order.yaml", "OSCILATE 1.0.6: 12 to 15 s"},
    {"duffing_eleventh_order", "bench/specs/duffing_eleventh_order.yaml", "OSCILATE 1.0.6: not measured (30 to 40 s at order seven)"},
    {"mathieu_first_tongue", "tests/specs/textbook/mathieu_first_tongue.yaml", ""},
    {"van_der_pol_third_order", "tests/specs/textbook/van_der_pol_third_order.yaml", ""},
}};

}  // namespace secular::bench
