#include "study/study_figures.h"
#include "study/numbers.h"

#include "io/interrupt.h"
#include "plot/toolkit.h"
#include "plot/gnuplot.h"
#include "symbolic/print/tex_names.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <optional>
#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace secular {

namespace fs = std::filesystem;

std::vector<figures::FigureRecord> certification_figures(const Study& study, const figures::FiguresOptions& options,
                                                         const CertifyOutcome* done) {
    std::optional<CertifyOutcome> own;
    if (done == nullptr) {
        own = certify(study);
        done = &*own;
    }
    std::vector<figures::EnvelopeSeries> runs;
    for (const auto& run : done->result.runs) runs.push_back({run.eps, done->predicted.flow_timescale, run.t, run.r_full, run.r_slow});
    std::vector<figures::FigureRecord> out;
    out.push_back(figures::envelope_figure(study.name(), runs, options));
    out.push_back(figures::certification_figure({figures::error_series(study.name(), *done)}, options, "errors_" + study.name()));
    return out;
}

namespace {

struct PlaneFlow {
    const generated::GeneratedFlow& flow;
    const std::vector<double>& p;
    std::array<double, 2> f(double x, double y) const {
        const double s[2] = {x, y};
        double d[2] = {0, 0};
        flow.rhs(0, s, d, p.data());
        return {d[0], d[1]};
    }
    std::array<double, 4> jac(double x, double y) const {
        const double s[2] = {x, y};
        std::array<double, 4> j{};
        flow.jacobian(0, s, j.data(), p.data());
        return j;
    }
};

struct FixedPointFound {
    double x = 0, y = 0;
    std::complex<double> l1, l2;
    FixedPointType type = FixedPointType::undetermined;
    bool circle = false;  // one of a circle of fixed points (then `type` is degenerate)
    std::optional<bool> stable;
    [[nodiscard]] std::string type_text() const { return circle ? "circle" : to_string(type); }
};

// The type from the eigenvalues of the 2x2 Jacobian (the one classifier, symbolic/analysis/analysis.h);
// a centre or a degenerate point leaves the stability undecided.
void classify(FixedPointFound& fp, const std::array<double, 4>& j) {
    const double tr = j[0] + j[3], det = j[0] * j[3] - j[1] * j[2];
    const auto l = planar_eigenvalues(tr, det);
    fp.l1 = l[0];
    fp.l2 = l[1];
    fp.type = fixed_point_type(l);
    fp.stable = is_stable(fp.type);
}

}  // namespace

std::vector<figures::FigureRecord> slow_portrait_figures(const Study& study, const figures::FiguresOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const auto& sys = study.compiled().system();
    const generated::GeneratedFlow* flow = sys.flow("slow_autonomous");
    if (flow == nullptr || flow->dimension() != 2 || flow->kinds[0] != generated::StateKind::amplitude_re || !study.spec().certify ||
        study.spec().certify->eps.empty())
        return {};
    const double eps = study.spec().certify->eps.front();
    const StudyNumbers at = study.at(eps);
    const std::vector<double> p = at.parameters();
    const PlaneFlow pf{*flow, p};
    // The certify start in the slow state (the frame is the identity at T = 0).
    const std::vector<double> y0 = at.initial_state();
    std::vector<double> a0(sys.slow().dimension(), 0.0);
    sys.initial_amplitudes(y0.data(), a0.data(), p.data());
    const double sx = a0.size() >= 2 ? a0[0] : 0, sy = a0.size() >= 2 ? a0[1] : 0;

    // Fixed points: Newton from grids of starts over three ranges (the slow amplitude is of order
    // one in the expansion's scaling, the start may be anywhere).
    std::vector<FixedPointFound> fixed;
    const double base = std::max(1.0, 2 * std::hypot(sx, sy));
    for (const double reach : {0.25 * base, base, 4 * base}) {
        const int n = 15;
        for (int i = 0; i < n; ++i) {
            for (int k = 0; k < n; ++k) {
                double x = -reach + 2 * reach * i / (n - 1), y = -reach + 2 * reach * k / (n - 1);
                bool converged = false;
                for (int it = 0; it < 60; ++it) {
                    const auto f = pf.f(x, y);
                    const auto j = pf.jac(x, y);
                    const double det = j[0] * j[3] - j[1] * j[2];
                    if (!std::isfinite(det) || std::abs(det) < 1e-300) break;
                    const double dx = (j[3] * f[0] - j[1] * f[1]) / det, dy = (-j[2] * f[0] + j[0] * f[1]) / det;
                    x -= dx;
                    y -= dy;
                    if (!std::isfinite(x) || !std::isfinite(y) || std::hypot(x, y) > 100 * reach) break;
                    if (std::hypot(dx, dy) < 1e-13 * std::max(1.0, std::hypot(x, y))) {
                        const auto r = pf.f(x, y);
                        converged = std::hypot(r[0], r[1]) < 1e-10 * std::max(1.0, std::hypot(x, y));
                        break;
                    }
                }
                if (!converged) continue;
                FixedPointFound fp{x, y, {}, {}, {}, false, {}};
                classify(fp, pf.jac(x, y));
                // A circle of fixed points (the phase is free: a limit cycle of the full
                // equations): one entry per circle, by its radius.
                const bool circle = fp.type == FixedPointType::degenerate && std::abs(fp.l2) > 1e-6 && std::hypot(x, y) > 1e-9;
                if (circle) {
                    fp.circle = true;
                    fp.stable = fp.l2.real() < 0;
                }
                bool seen = false;
                for (const auto& q : fixed) {
                    seen = seen || std::hypot(q.x - x, q.y - y) < 1e-7 * std::max(1.0, reach) ||
                           (circle && q.circle && std::abs(std::hypot(q.x, q.y) - std::hypot(x, y)) < 1e-7 * std::max(1.0, reach));
                }
                if (!seen) fixed.push_back(fp);
            }
        }
    }
    double far = std::hypot(sx, sy);
    for (const auto& q : fixed) far = std::max(far, std::hypot(q.x, q.y));
    double L = far > 0 ? 1.4 * far : 1.0;

    // Trajectories by RK4 in the slow time, forward from a grid of starts and from the certify start.
    auto trajectory = [&](double x, double y, double span, int steps) {
        std::vector<std::array<double, 2>> pts{{x, y}};
        const double h = span / steps;
        for (int s = 0; s < steps; ++s) {
            const auto k1 = pf.f(x, y);
            const auto k2 = pf.f(x + 0.5 * h * k1[0], y + 0.5 * h * k1[1]);
            const auto k3 = pf.f(x + 0.5 * h * k2[0], y + 0.5 * h * k2[1]);
            const auto k4 = pf.f(x + h * k3[0], y + h * k3[1]);
            x += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
            y += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
            if (!std::isfinite(x) || !std::isfinite(y) || std::max(std::abs(x), std::abs(y)) > 3 * L) break;
            pts.push_back({x, y});
        }
        return pts;
    };
    // The time span: a few times the slowest rate of the flow at its range.
    double rate = 0;
    for (int i = 0; i < 5; ++i) {
        for (int k = 0; k < 5; ++k) {
            const auto f = pf.f(-L + 2 * L * i / 4, -L + 2 * L * k / 4);
            rate = std::max(rate, std::hypot(f[0], f[1]));
        }
    }
    const double span = rate > 0 ? 6 * L / rate : 10.0;
    figures::detail::Context ctx;
    figures::detail::init_context(ctx, options);
    const fs::path& out = ctx.out;
    const std::string stem = "slowportrait_" + study.name();
    figures::DataTable curves({"x", "y"}), arrows({"x", "y", "dx", "dy"}), start_curve({"x", "y"}), points({"x", "y", "kind"});
    // The certify start over the whole certify horizon (in the slowest scale T_k, t = horizon /
    // eps^k), in the flow's time T_j: horizon * eps^(j - k); at least the grid's span.
    const std::string flow_time(flow->time);
    std::size_t digits = flow_time.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(flow_time[digits - 1])) != 0) --digits;
    const int flow_k = digits < flow_time.size() ? std::stoi(flow_time.substr(digits))
                                                   : (study.spec().timescales.size() > 1 ? study.spec().timescales[1] : 1);
    const int slowest_k = study.spec().timescales.empty() ? flow_k : study.spec().timescales.back();
    const double horizon = study.spec().certify->horizon * std::pow(eps, flow_k - slowest_k);
    const double start_span = std::isfinite(horizon) && horizon > 0 ? horizon : span;
    // RK4 steps no longer than the grid trajectories' (span / 2000), at most 200000.
    const int start_steps = static_cast<int>(std::clamp(std::ceil(start_span / (span / 2000)), 4000.0, 200000.0));
    const auto start_points = trajectory(sx, sy, start_span, start_steps);
    const std::size_t stride = std::max<std::size_t>(1, start_points.size() / 20000);
    for (std::size_t i = 0; i < start_points.size(); i += stride) start_curve.row({start_points[i][0], start_points[i][1]});
    if ((start_points.size() - 1) % stride != 0) start_curve.row({start_points.back()[0], start_points.back()[1]});
    // The range holds the start's whole trajectory too (it stops at 3 L), not only the fixed points.
    double reach = 0;
    for (const auto& q : start_points) reach = std::max({reach, std::abs(q[0]), std::abs(q[1])});
    L = std::max(L, 1.08 * reach);
    const int n = 7;
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < n; ++k) {
            const auto pts = trajectory(-L + 2 * L * i / (n - 1), -L + 2 * L * k / (n - 1), span, 2000);
            for (const auto& q : pts) curves.row({q[0], q[1]});
            curves.gap();
            if (pts.size() > 20) {
                const auto& q = pts[pts.size() / 4];
                const auto f = pf.f(q[0], q[1]);
                const double norm = std::hypot(f[0], f[1]);
                if (norm > 0) arrows.row({q[0], q[1], 0.06 * L * f[0] / norm, 0.06 * L * f[1] / norm});
            }
        }
    }
    nlohmann::json fps = nlohmann::json::array();
    figures::DataTable circles({"x", "y", "stable"});
    for (const auto& q : fixed) {
        if (q.circle) {
            const double rad = std::hypot(q.x, q.y);
            for (int k = 0; k <= 200; ++k) circles.row({rad * std::cos(2 * M_PI * k / 200), rad * std::sin(2 * M_PI * k / 200), *q.stable ? 0.0 : 1.0});
            circles.gap();
        } else {  // a circle is drawn as one, not as the point of it Newton met
            points.row({q.x, q.y, q.stable.has_value() ? (*q.stable ? 0.0 : 1.0) : 2.0});
        }
        fps.push_back({{"re", q.x}, {"im", q.y}, {"modulus", std::hypot(q.x, q.y)}, {"type", q.type_text()},
                       {"note", q.circle ? "every point at this modulus is fixed: a limit cycle of the full equations" : ""},
                       {"stable", q.stable ? nlohmann::json(*q.stable) : nlohmann::json(nullptr)},
                       {"eigenvalues", {{{"re", q.l1.real()}, {"im", q.l1.imag()}}, {{"re", q.l2.real()}, {"im", q.l2.imag()}}}}});
    }
    curves.write(out / "data" / (stem + "_curves.dat"));
    arrows.write(out / "data" / (stem + "_arrows.dat"));
    start_curve.write(out / "data" / (stem + "_start.dat"));
    points.row({NAN, NAN, NAN});  // never empty: gnuplot refuses an empty file
    points.write(out / "data" / (stem + "_fixed.dat"));
    circles.row({NAN, NAN, NAN});
    circles.write(out / "data" / (stem + "_circles.dat"));

    // The key lists what is drawn: a kind of fixed point only when there is one of that kind.
    int kinds[3] = {0, 0, 0};
    int circle_count = 0;
    for (const auto& q : fixed) {
        if (q.circle) {
            ++circle_count;
        } else {
            ++kinds[q.stable.has_value() ? (*q.stable ? 0 : 1) : 2];
        }
    }
    const std::string re = std::string(flow->state[0]), im = std::string(flow->state[1]);
    const std::string amplitude = std::string(flow->state[0]).substr(0, 3) == "Re(" && re.back() == ')' ? re.substr(3, re.size() - 4) : "";
    const auto tex = [&study](const std::string& name) { return figures::tex_to_enhanced(tex_name(name, study.spec().tex)); };
    std::ostringstream g;
    g << "set encoding utf8\nset title " << figures::quote("Slow flow of " + study.name() + " in its rotating frame (" + std::string(flow->time) +
                                                          "), eps = " + figures::detail::num(eps, 4) + ": trajectories, fixed points")
      << " noenhanced\n";
    // Re A, Im A with the amplitude's TeX name (the spec's `tex:`), as enhanced text.
    g << "set xlabel " << figures::quote(amplitude.empty() ? figures::tex_to_enhanced(re) : "Re " + tex(amplitude)) << "\nset ylabel "
      << figures::quote(amplitude.empty() ? figures::tex_to_enhanced(im) : "Im " + tex(amplitude)) << "\n";
    g << "set size ratio -1\nset xrange [" << -L << ":" << L << "]\nset yrange [" << -L << ":" << L << "]\nset grid lc rgb '#eeeeee'\n";
    g << "set key below\n";
    std::vector<std::string> plots{
        figures::quote("data/" + stem + "_curves.dat") + " using 1:2 with lines lc rgb '#7f7f7f' lw 1 notitle",
        figures::quote("data/" + stem + "_arrows.dat") + " using 1:2:3:4 with vectors head filled size screen 0.012,20 lc rgb '#404040' notitle"};
    if (start_curve.rows() > 0)
        plots.push_back(figures::quote("data/" + stem + "_start.dat") + " using 1:2 with lines lc rgb '#1f77b4' lw 3 title 'from the certify initial state, " +
                        figures::detail::num(start_span, 4) + " in " + std::string(flow->time) + "' noenhanced");
    if (circle_count > 0)
        plots.push_back(figures::quote("data/" + stem + "_circles.dat") + " using 1:2 with lines lc rgb '#2ca02c' lw 3 dt 2 title 'circle of fixed points (a limit cycle)'");
    const char* styles[3] = {"pt 7 ps 2 lc rgb '#2ca02c' title 'stable fixed point'", "pt 7 ps 2 lc rgb '#d62728' title 'unstable fixed point'",
                             "pt 6 ps 2 lw 2 lc rgb '#000000' title 'centre or degenerate'"};
    for (int k = 0; k < 3; ++k) {
        if (kinds[k] > 0)
            plots.push_back(figures::quote("data/" + stem + "_fixed.dat") + " using 1:($3 == " + std::to_string(k) + " ? $2 : 1/0) with points " + styles[k]);
    }
    figures::detail::write_plot_command(g, plots);
    figures::FigureRecord r;
    r.label = "slowportrait:" + study.name();
    r.name = stem;
    r.system = study.name();
    r.shows = "the slow flow's trajectories in its rotating frame, its fixed points by type, the certify start's trajectory";
    r.measured["fixed_points"] = fps;
    r.measured["eps"] = eps;
    r.measured["range"] = L;
    r.measured["start"] = {sx, sy};
    r.measured["start_span"] = start_span;  // the certify start's trajectory, in the flow's time
    r.notes.push_back("fixed points by Newton's method from a 15 x 15 grid of starts on the generated slow flow and its Jacobian; type from the Jacobian's eigenvalues");
    r.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    figures::detail::finish(ctx, r, figures::PlotScript{stem, 900, 900, g.str()},
                            {stem + "_curves.dat", stem + "_arrows.dat", stem + "_start.dat", stem + "_fixed.dat", stem + "_circles.dat"});
    figures::detail::render_one(ctx, r, options);
    return {r};
}

}  // namespace secular

namespace secular::figures {

ErrorSeries error_series(const std::string& system, const CertifyOutcome& outcome) {
    const auto& result = outcome.result;
    ErrorSeries errors;
    errors.system = system;
    errors.expected_order = result.expected_order;
    errors.lower_bound = result.expected_is_lower_bound;
    errors.fitted_order = result.fitted_order;
    errors.verdict = result.verdict;
    for (const auto& run : result.runs) {
        errors.eps.push_back(run.eps);
        errors.error.push_back(run.error);
        errors.phase_error.push_back(run.phase_error);
    }
    return errors;
}

namespace {

// Each study with a `certify` section: its envelope, its errors and its slow portrait, added to
// the result (and the spec listed as drawn, no longer as skipped).
void add_each_certification(const std::vector<StudyToDraw>& specs, const FiguresOptions& options, FiguresResult& result) {
    const auto say = [&options](const std::string& line) {
        if (options.progress) options.progress(line);
    };
    for (const auto& spec : specs) {
        const Study* study = spec.study;
        if (study == nullptr || !study->spec().certify) continue;
        say("figures: " + study->name() + ": certification runs for the envelope and the error figures");
        for (auto& record : certification_figures(*study, options)) result.figures.push_back(std::move(record));
        for (auto& record : slow_portrait_figures(*study, options)) result.figures.push_back(std::move(record));
        for (const auto& note : study->compiled().notes()) say("figures: " + note);
        if (std::find(result.systems.begin(), result.systems.end(), study->name()) == result.systems.end()) {
            result.systems.push_back(study->name());
            const std::string file = spec.file.string();
            std::erase_if(result.skipped, [&file](const std::string& s) { return s.rfind(file, 0) == 0; });
        }
    }
}

}  // namespace

Drawing draw(const std::vector<StudyToDraw>& specs, FiguresOptions options, const CertificationFigures& certification) {
    std::vector<std::filesystem::path> files;
    for (const auto& [file, study] : specs) {
        files.push_back(file);
        if (study == nullptr) continue;
        try {
            options.prepared[file.lexically_normal().string()] = {&study->spec(), &study->derivation(), &study->analysis()};
        } catch (...) {
            io::rethrow_if_interrupted();
            // Its analysis failed: make_figures derives it again and reports the failure with its place.
        }
    }
    // figures.json is written below, once the certification figures are drawn too.
    options.final_index = false;
    Drawing drawing;
    drawing.result = make_figures(files, options);
    try {
        if (certification.combined) {
            std::vector<ErrorSeries> series;
            for (const auto& [system, outcome] : certification.runs) {
                if (outcome != nullptr) series.push_back(error_series(system, *outcome));
            }
            if (!series.empty()) drawing.combined = certification_figure(series, options);
        } else {
            add_each_certification(specs, options, drawing.result);
        }
        write_figures_index(options.output, drawing.result);
        io::check_interrupted();  // a signal as it was written: the index says interrupted
    } catch (...) {
        mark_index_incomplete(options.output);
        throw;
    }
    return drawing;
}

}  // namespace secular::figures
