// The figures (plot/figures.h): the numeric pieces (expression evaluation, contours,
// roots, demodulation) against known answers, and the figures' data against what the
// captions claim: the separatrices pass through the derived saddles, the Tonguenonlin maxima
// increase with delta1 (and do not for a hardening spring), the slow period diverges at the
// separatrix of the dimer in a well, only eta = 1/2 is amplified in DimereSlidingRP.
#include "plot/certification_plot.h"
#include "plot/figures.h"
#include "plot/contour.h"
#include "numeric/lambdify.h"
#include "plot/toolkit.h"
#include "paper/figures/paper_figures.h"
#include "plot/gnuplot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

namespace fg = secular::figures;
namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;

fs::path temp_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("secular_test_figures_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

fg::FiguresResult run(const std::vector<fs::path>& specs, const std::vector<std::string>& only, const std::string& dir,
                      bool render = false) {
    fg::FiguresOptions o;
    o.output = temp_dir(dir);
    o.render = render;
    o.only = only;
    o.drivers = {secular::paper::figure_driver()};
    return fg::make_figures(specs, o);
}

const fs::path duffing = SECULAR_SOURCE_DIR "/derivations/parametric_duffing.yaml";
const fs::path well = SECULAR_SOURCE_DIR "/derivations/dimer_well.yaml";
const fs::path sliding = SECULAR_SOURCE_DIR "/derivations/dimer_sliding.yaml";

const fg::FigureRecord& get(const fg::FiguresResult& r, const std::string& name) {
    const fg::FigureRecord* f = r.find(name);
    if (!f) throw std::runtime_error("no figure " + name);
    return *f;
}

}  // namespace

// ---- the numeric pieces ---------------------------------------------------------------------

TEST(FiguresEval, AgreesWithGinacEvalf) {
    const GiNaC::realsymbol x("x"), y("y");
    const GiNaC::ex e = GiNaC::sin(x) * GiNaC::pow(y, 3) - GiNaC::numeric(3, 7) * GiNaC::exp(x / 2) + GiNaC::sqrt(1 + y * y) / (x * x + 2) +
                        GiNaC::cos(2 * x - y) * GiNaC::pow(x * x + 1, GiNaC::numeric(-3, 2)) + GiNaC::pow(y, -2) + GiNaC::Pi * x;
    const secular::numeric::LambdifiedExpr c(e, {x, y});
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(0.3, 2);
    for (int k = 0; k < 50; ++k) {
        const double a = U(rng), b = U(rng);
        const double want = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(GiNaC::lst{x == a, y == b}))).to_double();
        EXPECT_NEAR(c({a, b}), want, 1e-13 * std::max(1.0, std::abs(want))) << a << " " << b;
    }
}

TEST(FiguresEval, RejectsWhatItCannotEvaluate) {
    const GiNaC::realsymbol x("x"), z("z");
    EXPECT_THROW(secular::numeric::LambdifiedExpr(x + z, {x}), std::invalid_argument);                    // z has no value
    EXPECT_THROW(secular::numeric::LambdifiedExpr(x + GiNaC::I, {x}), std::invalid_argument);             // complex
    EXPECT_THROW(secular::numeric::LambdifiedExpr(GiNaC::zeta(x), {x}), std::invalid_argument);           // unknown function
}

TEST(FiguresContour, CircleIsOneClosedCurve) {
    const fg::Grid g = fg::sample_grid([](double x, double y) { return x * x + y * y; }, -1, 1, 101, -1, 1, 101);
    const auto lines = fg::contour(g, 0.25);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_TRUE(lines[0].closed);
    for (const auto& p : lines[0].points) EXPECT_NEAR(std::hypot(p.x, p.y), 0.5, 2e-3);
    // Distance from the centre to the curve is the radius; from a point on it, ~0.
    EXPECT_NEAR(fg::distance_to(lines[0], {0, 0}), 0.5, 2e-3);
    EXPECT_LT(fg::distance_to(lines[0], {0.5, 0}), 2e-3);
}

TEST(FiguresContour, GraphIsOneOpenCurveAcrossTheDomain) {
    const fg::Grid g = fg::sample_grid([](double x, double y) { return y - 0.3 * std::cos(x); }, -pi, pi, 81, -1, 1, 41);
    const auto lines = fg::contour(g, 0.1);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_FALSE(lines[0].closed);
    EXPECT_TRUE(lines[0].left);
    EXPECT_TRUE(lines[0].right);
    EXPECT_NEAR(lines[0].max_y(), 0.4, 1e-3);
}

TEST(FiguresNumerics, UpperRootAndDemodulation) {
    // (r - 0.2)(r - 0.7) = 0: the upper root.
    EXPECT_NEAR(fg::detail::upper_root([](double r) { return (r - 0.2) * (r - 0.7); }, 0, 1), 0.7, 1e-12);
    EXPECT_NEAR(fg::detail::upper_root([](double r) { return r * r; }, 1e-8, 1), 1e-4, 1e-12);
    EXPECT_TRUE(std::isnan(fg::detail::upper_root([](double r) { return r * r; }, 4, 1)));
    // q = 2 s a(t) cos(t + phi) with a slowly varying a: Z = a exp(i phi).
    secular::numeric::Trajectory tr;
    tr.dim = 2;
    const std::size_t per = 32;
    const double s = 0.1, phi = 0.7;
    for (std::size_t i = 0; i <= 40 * per; ++i) {
        const double t = 2 * pi * static_cast<double>(i) / per;
        const double a = 1 + 0.001 * t;
        tr.t.push_back(t);
        tr.y.push_back(2 * s * a * std::cos(t + phi));
        tr.y.push_back(-2 * s * a * std::sin(t + phi) + 2 * s * 0.001 * std::cos(t + phi));
    }
    const auto d = fg::detail::demodulate(tr, 0, 1.0, 2 * s, per);
    ASSERT_FALSE(d.z.empty());
    for (std::size_t i = 0; i < d.z.size(); i += 97) {
        EXPECT_NEAR(std::abs(d.z[i]), 1 + 0.001 * d.t[i], 1e-4) << d.t[i];
        EXPECT_NEAR(std::arg(d.z[i]), phi, 1e-3) << d.t[i];
    }
}

// ---- fig:portraitmathieu: the separatrix passes through the derived saddles -------------------

TEST(Figures, PortraitSeparatricesPassThroughTheSaddles) {
    const auto r = run({duffing}, {"portraitmathieu_b", "portraitmathieu_c"}, "portrait");
    const auto& b = get(r, "portraitmathieu_b");
    const auto& c = get(r, "portraitmathieu_c");
    // (b): the separatrix H = 0 reaches A = 0 (R -> 0); (c): H = H_SP through the two saddles.
    EXPECT_EQ(b.measured["separatrix_levels"].size(), 1u);
    EXPECT_NEAR(b.measured["separatrix_levels"][0].get<double>(), 0, 1e-14);
    int saddles = 0;
    for (const auto& fp : c.measured["fixed_points"]) {
        if (fp["kind"] == "saddle") {
            ++saddles;
            EXPECT_LT(fp["separatrix_distance"].get<double>(), 0.01) << fp.dump();
            EXPECT_NEAR(fp["H"].get<double>(), -(0.75 - 0.5) * (0.75 - 0.5) / 6, 1e-12);
        }
    }
    EXPECT_EQ(saddles, 2);
    for (const auto& fp : b.measured["fixed_points"]) {
        if (fp["kind"] == "saddle") {
            EXPECT_LT(fp["separatrix_distance"].get<double>(), 0.01) << fp.dump();
        }
    }
    // The check can fail: a centre is not on the separatrix.
    const fs::path dir = fs::temp_directory_path() / "secular_test_figures_portrait" / "data";
    std::ifstream in(dir / "portraitmathieu_c_sep.dat");
    fg::Polyline sep;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        fg::Point p;
        ss >> p.x >> p.y;
        sep.points.push_back(p);
    }
    ASSERT_GT(sep.points.size(), 10u);
    EXPECT_GT(fg::distance_to(sep, {pi / 2, std::sqrt((0.75 + 0.5) / 3)}, 2 * pi, 1.1), 0.05);
    // Closed curves lie between the centres' and the saddles' levels, as the paper says.
    const auto closed = c.measured["closed_H_range"];
    EXPECT_GT(closed[0].get<double>(), -(1.25 * 1.25) / 6);
    EXPECT_LT(closed[1].get<double>(), -(0.25 * 0.25) / 6);
    // The green trajectory of (b): R(0) = 8.16e-3 for H = 1e-4/6.
    EXPECT_NEAR(b.measured["green"]["R_at_phi0"].get<double>(), 8.16e-3, 5e-6);
}

// ---- fig:Tonguenonlin: the maximum increases with delta1 --------------------------------------

TEST(Figures, TonguenonlinMaximaIncreaseWithDelta1) {
    const auto r = run({duffing}, {"Tonguenonlin"}, "tongue");
    const auto& t = get(r, "Tonguenonlin");
    EXPECT_TRUE(t.measured["maximum_increases_with_delta1"].get<bool>());
    EXPECT_TRUE(t.measured["travelled_right_to_left"].get<bool>());
    for (const auto& c : t.measured["trajectories"]) {
        // Close to the separatrix maximum sqrt((2 delta1 + 1)/3), H being of order R0^2.
        EXPECT_NEAR(c["R_at_pi_over_2"].get<double>(), c["separatrix_max_sqrt((2delta1+1)/3)"].get<double>(), 1e-3) << c.dump();
    }
    EXPECT_TRUE(t.differences.empty());
}

// The same check on a wrong input fails: with a hardening cubic (u'' = ... - u^3) the
// effective detuning grows with R and the maxima decrease with delta1.
TEST(Figures, TonguenonlinCheckFailsForAHardeningSpring) {
    std::ifstream in(duffing);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const std::string from = "*u + u^3\"";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "*u - u^3\"");
    const fs::path dir = temp_dir("hardening_spec");
    const fs::path spec = dir / "parametric_duffing.yaml";
    std::ofstream(spec) << text;
    const auto r = run({spec}, {"Tonguenonlin"}, "hardening");
    const auto& t = get(r, "Tonguenonlin");
    EXPECT_FALSE(t.measured["maximum_increases_with_delta1"].get<bool>());
    EXPECT_FALSE(t.differences.empty());
}

// ---- fig:PortraitPhaseCalc: J values, and the period diverges at the separatrix ---------------

TEST(Figures, PortraitPhaseCalcPeriodDivergesAtTheSeparatrix) {
    const auto r = run({well}, {"PortraitPhaseCalc"}, "calc");
    const auto& b = get(r, "PortraitPhaseCalc_bottom");
    const double jsep = b.measured["separatrix_J"].get<double>();
    EXPECT_NEAR(jsep, 0.125 - 0.158, 1e-12);
    // Closed orbits approaching the separatrix from inside (chi0 -> 0): the period grows
    // without bound, like log(1/|J - J_sep|).
    std::vector<std::pair<double, double>> closed;  // (|J - J_sep|, period)
    for (const auto& s : b.measured["theory_sweep"]) {
        const double dj = s["J_minus_separatrix"].get<double>();
        if (dj < 0 && s["chi0"].get<double>() < 0.2) closed.push_back({-dj, s["period_T2"].get<double>()});
    }
    std::sort(closed.begin(), closed.end());
    ASSERT_GE(closed.size(), 6u);
    for (std::size_t k = 1; k < closed.size(); ++k) EXPECT_GT(closed[k - 1].second, closed[k].second) << k;
    EXPECT_GT(closed.front().second, 3 * closed.back().second);
    // Log divergence: the period per decade of |J - J_sep| is nearly constant.
    const double slope = (closed.front().second - closed[closed.size() / 2].second) /
                         std::log10(closed[closed.size() / 2].first / closed.front().first);
    EXPECT_GT(slope, 1);
    // The check can fail: far from the separatrix (|J - J_sep| > 0.02) the period stays bounded.
    double lo = 1e300, hi = 0;
    for (const auto& [dj, T] : closed) {
        if (dj > 0.02) {
            lo = std::min(lo, T);
            hi = std::max(hi, T);
        }
    }
    EXPECT_LT(hi, 3 * lo);
    // J of the caption: 0.013, -0.047, -0.082, -0.091, -0.075 hold to the printed digits,
    // chi0 = 0.001 gives -0.0333, not -0.034.
    const auto& top = get(r, "PortraitPhaseCalc_top");
    for (const auto& t : top.measured["trajectories"]) {
        const bool agrees = t["J_agrees_to_printed_digits"].get<bool>();
        EXPECT_EQ(agrees, t["chi0"].get<double>() != 0.001) << t.dump();
        // Numerics and theory: the same slow period within 5% away from the separatrix.
        if (t["chi0"].get<double>() >= 0.16 && t["chi0"].get<double>() <= 0.64) {
            EXPECT_NEAR(t["period_t_numerics"].get<double>() / t["period_t_theory"].get<double>(), 1, 0.05) << t.dump();
        }
    }
    EXPECT_TRUE(top.measured["J_equals_eq:valJ"].get<bool>());
    const auto& up = get(r, "evoltimedata_upper");
    EXPECT_NEAR(up.measured["J_derived"].get<double>(), 0.125 - 0.5 * 0.52 * 0.48 - 0.158 * 0.48, 1e-12);
}

// ---- fig:DimereSlidingRP: only eta = 1/2 (inside 0 < eta < 1) is amplified --------------------

TEST(Figures, DimereSlidingRPAmplifiesInsideTheTongueOnly) {
    const auto r = run({sliding}, {"DimereSlidingRP"}, "rp", /*render=*/true);
    for (const char* name : {"DimereSlidingRP_left", "DimereSlidingRP_center", "DimereSlidingRP_right"}) {
        const auto& f = get(r, name);
        const double amp = f.measured["amplification_y_max/y0"].get<double>();
        if (f.measured["inside_derived_tongue"].get<bool>()) {
            EXPECT_GT(amp, 50) << name;
        } else {
            EXPECT_LT(amp, 5) << name;
        }
        EXPECT_NEAR(f.measured["spring_constant_1/4-eps^2_eta"].get<double>(), f.measured["paper_spring_constant"].get<double>(), 1e-12);
    }
    // Rendered: PNG and SVG exist and look like images.
    if (r.rendered) {
        const fs::path dir = fs::temp_directory_path() / "secular_test_figures_rp";
        std::ifstream png(dir / "DimereSlidingRP_center.png", std::ios::binary);
        char magic[4] = {};
        png.read(magic, 4);
        EXPECT_EQ(std::string(magic + 1, 3), "PNG");
        std::ifstream svg(dir / "DimereSlidingRP_center.svg");
        std::stringstream s;
        s << svg.rdbuf();
        EXPECT_NE(s.str().find("<svg"), std::string::npos);
        EXPECT_TRUE(fs::exists(dir / "figures.json"));
    } else {
        GTEST_SKIP() << "gnuplot did not render: " << r.render_message;
    }
}

TEST(Figures, SpecFilesOfAFolder) {
    const auto files = fg::spec_files(SECULAR_SOURCE_DIR "/derivations");
    bool has_duffing = false;
    for (const auto& f : files) {
        EXPECT_EQ(f.string().find(".claims."), std::string::npos);
        has_duffing = has_duffing || f.filename() == "parametric_duffing.yaml";
    }
    EXPECT_TRUE(has_duffing);
    EXPECT_THROW(fg::spec_files("/nonexistent/folder"), secular::InputError);
}

// ---- against_paper: the paper's numbers beside the tool's --------------------------------------

TEST(Figures, DimereSlidingAgainstThePaper) {
    const auto r = run({sliding}, {"DimereSliding_"}, "against_paper");
    const std::map<std::string, std::string> paper{{"DimereSliding_top", "200"}, {"DimereSliding_middle", "100"}, {"DimereSliding_bottom", "350"}};
    for (const auto& [name, value] : paper) {
        const auto& f = get(r, name);
        ASSERT_FALSE(f.against_paper.empty()) << name;
        bool found = false;
        for (const auto& c : f.against_paper) {
            if (c.quantity.rfind("y_max/y(0) of the full solution", 0) != 0) continue;
            found = true;
            EXPECT_EQ(c.paper, value) << name;
            EXPECT_FALSE(c.agrees) << name << ": " << c.measured;
            // The full solution peaks near 355, 178, 572.
            EXPECT_GT(std::stod(c.measured), 1.5 * std::stod(value)) << name;
        }
        EXPECT_TRUE(found) << name;
        // Serialized in the sidecar.
        std::ifstream in(fs::temp_directory_path() / "secular_test_figures_against_paper" / (name + ".json"));
        const auto j = nlohmann::json::parse(in);
        ASSERT_TRUE(j.contains("against_paper"));
        ASSERT_FALSE(j["against_paper"].empty());
        const auto& c0 = j["against_paper"][0];
        EXPECT_TRUE(c0.contains("quantity") && c0.contains("paper") && c0.contains("measured") && c0.contains("agrees"));
        // The consistent expansion (rotor phase Theta(T2)), when compiled in, follows the full solution.
        if (!f.measured["consistent_expansion"].is_null()) {
            EXPECT_NEAR(f.measured["consistent_expansion"]["R_max_full_over_consistent"].get<double>(), 1, 0.03) << name;
        }
    }
}

TEST(Figures, AgreesToPrintedDigits) {
    using fg::detail::agrees_to_printed;
    EXPECT_TRUE(agrees_to_printed(0.01340, "0.013"));
    EXPECT_FALSE(agrees_to_printed(-0.03334, "-0.034"));
    EXPECT_TRUE(agrees_to_printed(8.1633e-3, "8.16e-3"));
    EXPECT_FALSE(agrees_to_printed(355, "200"));   // 200 is printed to the hundred
    EXPECT_TRUE(agrees_to_printed(149, "100"));
    EXPECT_FALSE(agrees_to_printed(178, "100"));
    EXPECT_TRUE(agrees_to_printed(354.9, "350"));  // 350 to the ten
    EXPECT_FALSE(agrees_to_printed(572, "350"));
    EXPECT_FALSE(agrees_to_printed(1, "node"));
}

// ---- the certification figure of `secular paper` ------------------------------------------------

namespace {

std::vector<std::vector<double>> data_blocks(const fs::path& file, int column) {
    std::ifstream in(file);
    std::vector<std::vector<double>> blocks(1);
    std::string line;
    int blank = 0;
    while (std::getline(in, line)) {
        if (line.empty()) {
            if (++blank == 2) blocks.emplace_back();
            continue;
        }
        blank = 0;
        if (line[0] == '#') continue;
        std::istringstream ss(line);
        std::vector<double> v(4);
        ss >> v[0] >> v[1] >> v[2] >> v[3];
        blocks.back().push_back(v[static_cast<std::size_t>(column)]);
    }
    while (!blocks.empty() && blocks.back().empty()) blocks.pop_back();
    return blocks;
}

}  // namespace

TEST(Figures, CertificationFigure) {
    fg::FiguresOptions o;
    o.output = temp_dir("certify");
    o.render = false;
    // Error ~ eps^2 for the first; the second claims order 2 but its error goes as eps^1.
    // The first carries its error with the phase too (drawn open, dotted); the second none.
    fg::ErrorSeries good{"parametric_duffing", {0.04, 0.02, 0.01}, {1.6e-3, 4e-4, 1e-4}, 2, false, 2.0, secular::numeric::Certification::certified,
                         {3.2e-3, 8e-4, 2e-4}};
    fg::ErrorSeries bad{"dimer_sliding", {0.2, 0.1, 0.05}, {0.2, 0.1, 0.05}, 2, false, 1.0, secular::numeric::Certification::not_certified, {}};
    const fg::FigureRecord f = fg::certification_figure({good, bad}, o);
    EXPECT_EQ(f.label, "certify:errors");
    EXPECT_EQ(f.name, "certification_errors");
    for (const auto& file : f.files) {
        if (file.ends_with(".png") || file.ends_with(".svg")) continue;
        EXPECT_TRUE(fs::exists(o.output / file)) << file;
    }
    EXPECT_TRUE(fs::exists(o.output / "certification_errors.gp"));
    std::ifstream in(o.output / "certification_errors.json");
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j["measured"]["series"].size(), 2u);
    EXPECT_EQ(j["measured"]["series"][0]["system"], "parametric_duffing");
    EXPECT_EQ(j["measured"]["series"][1]["verdict"], "not certified");
    EXPECT_DOUBLE_EQ(j["measured"]["series"][0]["expected_order"].get<double>(), 2);
    // The dashed reference through the smallest eps: on the data where the order is right,
    // far from it where it is wrong.
    const auto err = data_blocks(o.output / "data/certification_errors.dat", 1);
    const auto ref = data_blocks(o.output / "data/certification_errors.dat", 2);
    ASSERT_EQ(err.size(), 2u);
    ASSERT_EQ(ref.size(), 2u);
    for (std::size_t i = 0; i < err[0].size(); ++i) EXPECT_NEAR(ref[0][i] / err[0][i], 1, 1e-9);
    EXPECT_NEAR(ref[1][0] / err[1][0], 1, 1e-9);                 // through the smallest eps
    EXPECT_NEAR(ref[1].back() / err[1].back(), 4, 1e-9);         // 4x off at eps = 0.2: slope 2 against 1
    // The error with the phase in the fourth column, sorted with the eps (smallest first).
    const auto phase = data_blocks(o.output / "data/certification_errors.dat", 3);
    ASSERT_EQ(phase.size(), 2u);
    ASSERT_EQ(phase[0].size(), 3u);
    EXPECT_DOUBLE_EQ(phase[0][0], 2e-4);
    EXPECT_DOUBLE_EQ(phase[0][2], 3.2e-3);
    EXPECT_EQ(j["measured"]["series"][0]["phase_error"].size(), 3u);
    // The legend carries the fitted and expected orders and the verdict.
    std::ifstream gp(o.output / "certification_errors.gp");
    std::stringstream s;
    s << gp.rdbuf();
    EXPECT_NE(s.str().find("fitted p = 2.00, expected 2 (certified)"), std::string::npos);
    EXPECT_NE(s.str().find("fitted p = 1.00, expected 2 (not certified)"), std::string::npos);
    EXPECT_NE(s.str().find("index 0 using 1:4 with linespoints"), std::string::npos);  // the one series with it
    EXPECT_EQ(s.str().find("index 1 using 1:4"), std::string::npos);
    EXPECT_NE(s.str().find("the error with the phase"), std::string::npos);
    EXPECT_THROW(fg::certification_figure({}, o), std::invalid_argument);
}

namespace {

TEST(PaperCaptions, ReadFromTheLatexSourceWithNestedBracesAndShortForms) {
    const std::string tex = "text\n\\begin{figure}[htb]\n\\includegraphics{}\n"
                            "\\caption{Phase portraits of~\\eqref{eq:a} for $\\delta_{1} = 0.25$ % a comment }\n and {nested} text.}\n"
                            "\\label{fig:one}\n\\end{figure}\n"
                            "\\begin{figure}\\caption[short]{Long \\{escaped\\} caption.}\\label{fig:two}\\end{figure}\n"
                            "\\begin{figure}\\includegraphics{}\\end{figure}\n";
    const auto c = secular::paper::parse_captions(tex, "paper.tex");
    ASSERT_EQ(c.size(), 2U);
    EXPECT_EQ(c.at("fig:one"), "Phase portraits of~\\eqref{eq:a} for $\\delta_{1} = 0.25$ % a comment }\n and {nested} text.");
    EXPECT_EQ(c.at("fig:two"), "Long \\{escaped\\} caption.");
    EXPECT_THROW(secular::paper::parse_captions("\\begin{figure}\\caption{open {brace}\\label{fig:x}\\end{figure}", "bad.tex"),
                 secular::InputError);
    EXPECT_THROW(secular::paper::parse_captions("\\begin{figure}\\caption{x}", "bad.tex"), secular::InputError);
}

TEST(PaperCaptions, ThePapersNineFiguresAreFoundInItsSource) {
    const fs::path tex = SECULAR_SOURCE_DIR "/../shared/paper/000_eda5bf1ee8af256e.txt";
    if (!fs::exists(tex)) GTEST_SKIP() << "the paper's source is not beside the repository";
    const auto c = secular::paper::read_captions(tex);
    for (const char* label : {"fig:portraitmathieu", "fig:compaMathieu", "fig:Tonguenonlin", "fig:energtrans", "fig:PortraitPhaseTheo",
                              "fig:PortraitPhaseCalc", "fig:evoltimedata", "fig:DimereSlidingRP", "fig:DimereSliding"}) {
        ASSERT_TRUE(c.count(label)) << label;
        EXPECT_GT(c.at(label).size(), 40U) << label;
    }
}

}  // namespace
