// The predicted order of the error of amplitude equations (symbolic/analysis/error_order.h): the
// expansion carried further, in the spec's own step of time scales, and the first omitted
// scale with a nonzero equation.
#include "symbolic/analysis/error_order.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace {

using secular::Spec;

Spec load(const std::string& relative) { return secular::load_spec(std::string(SECULAR_SOURCE_DIR) + "/" + relative); }

secular::PredictedOrder predict(const std::string& relative) {
    const Spec spec = load(relative);
    return secular::predict_error_order(spec, secular::derive(spec));
}

TEST(ErrorOrder, FirstOrderFlowErrsAtOrderOne) {
    // The parametric Duffing flow is on T1; T2 moves the amplitude (the paper's eq:amplitudeparametric).
    const auto p = predict("derivations/parametric_duffing.yaml");
    EXPECT_EQ(p.flow_timescale, 1);
    EXPECT_EQ(p.next_timescale, 2);
    EXPECT_EQ(p.order, 1);
    EXPECT_FALSE(p.lower_bound);
}

TEST(ErrorOrder, CarryingTheSecondOrderMovesTheErrorToOrderTwo) {
    // Free Duffing to second order: the flow is on T1 with its T2 correction included, so the
    // first omitted scale is T3 (nonzero: Nayfeh's omega has an eps^3 a^6 term).
    const auto first = predict("tests/specs/textbook/forced_duffing.yaml");
    const auto second = predict("tests/specs/textbook/duffing_second_order.yaml");
    EXPECT_EQ(second.flow_timescale, 1);
    EXPECT_EQ(second.next_timescale, 3);
    EXPECT_EQ(second.order, 2);
    EXPECT_EQ(first.order, 1);
}

TEST(ErrorOrder, ASymmetryThatRemovesTheNextScaleIsSkipped) {
    // The dimer in a well: dA/dT3 vanishes (odd expansion), the first nonzero omitted scale is T4.
    const auto p = predict("derivations/dimer_well.yaml");
    EXPECT_EQ(p.flow_timescale, 2);
    EXPECT_EQ(p.next_timescale, 4);
    EXPECT_EQ(p.order, 2);
}

TEST(ErrorOrder, ExtensionKeepsTheSpecsStepOfTimeScales) {
    // The sliding dimer with a slow rotor phase has scales T0, T2 only: the extension must not
    // bring in T1 (its Theta_T1 terms would be secular with nothing to absorb them), and the
    // rotor is carried no further than the oscillator (beyond, mixed derivatives of Theta).
    const Spec spec = load("derivations/dimer_sliding_phase.yaml");
    const Spec longer = secular::extend_expansion(spec);
    EXPECT_EQ(longer.timescales, (std::vector<int>{0, 2, 4}));
    const auto& x = longer.coordinates.at(0).expansion;
    const auto& y = longer.coordinates.at(1).expansion;
    EXPECT_EQ(x.back().power, 4);
    EXPECT_EQ(y.back().power, 5);
    // y was expanded in steps of eps: both eps^4 and eps^5 are added.
    EXPECT_EQ(y.size(), spec.coordinates.at(1).expansion.size() + 2);

    const auto p = secular::predict_error_order(spec, secular::derive(spec));
    EXPECT_EQ(p.flow_timescale, 2);
    EXPECT_EQ(p.next_timescale, 4);
    EXPECT_EQ(p.order, 2);
    EXPECT_FALSE(p.lower_bound);
    EXPECT_NE(p.reason.find("dB/dT4"), std::string::npos) << p.reason;
}

TEST(ErrorOrder, OneStepSpecsStillGetEveryScale) {
    const Spec spec = load("derivations/parametric_duffing.yaml");
    const Spec longer = secular::extend_expansion(spec);
    EXPECT_EQ(longer.timescales.back(), 2);
    EXPECT_TRUE(std::is_sorted(longer.timescales.begin(), longer.timescales.end()));
    EXPECT_EQ(std::count(longer.timescales.begin(), longer.timescales.end(), 1), 1);
}

}  // namespace
