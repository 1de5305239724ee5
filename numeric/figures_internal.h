// Shared pieces of the figures (numeric/figures.h): the loaded system, numeric fixed points,
// integration and demodulation helpers, plotting helpers, and the per-system builders.
//
// Threading: GiNaC is not thread-safe, so every builder does its symbolic work (derived
// expressions compiled with figures_eval.h, fixed points evaluated) in the calling thread
// and returns Tasks that touch only plain numbers; the tasks run in parallel.
#pragma once

#include "numeric/figures.h"
#include "numeric/floquet.h"
#include "numeric/figures_contour.h"
#include "numeric/figures_eval.h"
#include "numeric/gnuplot.h"
#include "numeric/integrator.h"
#include "symbolic/analysis.h"
#include "symbolic/derivation.h"
#include "symbolic/spec.h"

#include <chrono>
#include <complex>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace secular::figures::detail {

namespace fs = std::filesystem;
using cplx = std::complex<double>;

struct Context {
    fs::path out;   // the output folder
    fs::path data;  // out / "data"
    // Figure captions by label, read from a paper's LaTeX source (FiguresOptions::captions);
    // never null inside make_figures().
    const std::map<std::string, std::string>* captions = nullptr;
    std::function<void(const std::string&)> progress_sink;
    // The size and the image formats of every panel (FiguresOptions::size, formats): finish()
    // gives them to each panel's script.
    FigureSize size = FigureSize::screen;
    std::vector<std::string> formats{"png", "svg"};
    std::mutex mutex;
    void progress(const std::string& line);
};

// ctx writing into options.output (and its data/ folder, created), with its progress sink and captions.
void init_context(Context& ctx, const FiguresOptions& options);

// One task computes one or more panels: numerics only (no GiNaC), writes its data files,
// scripts and sidecars, returns the records. `produces`: the file stems (or their common
// prefix, e.g. "compaMathieu") it writes, for FiguresOptions::only.
struct Task {
    std::vector<std::string> produces;
    std::function<std::vector<FigureRecord>(Context&)> run;
};

struct SystemModel {
    fs::path file;
    Spec spec;
    Derivation derivation;
    Analysis analysis;
    // The full equations in first-order form: state (q1, q1', q2, q2', ...), parameters
    // (eps, then the spec's parameters in order), time the spec's.
    CompiledSystem full;
    std::vector<std::string> state_names;
    std::vector<std::string> parameter_names;  // eps first
};
// From `prepared` when given (copies), else loaded, derived and analysed here.
SystemModel load_model(const fs::path& file, const PreparedSpec* prepared = nullptr);

// The parameter array of `full` (eps first); `values` must give every spec parameter.
std::vector<double> full_parameters(const SystemModel& m, double eps, const std::map<std::string, double>& values);

// A derived invariant by name ("H", "N"); throws std::runtime_error when absent.
const Invariant& invariant(const Analysis& a, const std::string& name);

// A derived fixed point evaluated at given parameter values.
struct FixedPointValue {
    std::map<std::string, double> values;  // x, y (Cartesian) or chi, cos_theta, sin_theta
    bool exists = true;                    // real, and its conditions hold
    double trace = 0, det = 0;
    std::string kind;                      // saddle, centre, node, focus, degenerate
    std::string symbolic;                  // analyze's classification
};
std::vector<FixedPointValue> evaluate_fixed_points(const std::vector<FixedPoint>& points, const GiNaC::exmap& at);
std::string classify_numeric(double trace, double det);

// The polar form of a derived single-amplitude invariant: A = R exp(I phi) substituted
// into an expression in the internal amplitude symbols; the result must be real.
GiNaC::ex polar_real(const SlowFlow& flow, const GiNaC::ex& e, const GiNaC::ex& R, const GiNaC::ex& phi);

// A GiNaC expression as the text the sidecars quote.
std::string ex_text(const GiNaC::ex& e);
// A numeric GiNaC expression (after evalf) as a double.
double ex_double(const GiNaC::ex& e);

// The right-hand sides dR/dT and dphi/dT of analyze's polar form for the radius R and phase phi.
struct PolarRates {
    GiNaC::ex dR, dphi;
};
PolarRates polar_rates(const Analysis& a, const GiNaC::ex& R, const GiNaC::ex& phi);

// A tongue of analyze in numbers: its edges, and "lower < parameter < upper" as text.
struct TongueBounds {
    double lower = 0, upper = 0;
    std::string text;
};
TongueBounds tongue_bounds(const Tongue& t, const std::string& parameter);
// sqrt(-det) of the tongue's linearisation at its centre (the parameter halfway between its
// edges): the amplitude equation's growth rate there.
double tongue_growth_at_centre(const Tongue& t, const GiNaC::ex& parameter);

// ---- numerics ----------------------------------------------------------------------------

numeric::OdeSystem ode_of(const CompiledSystem& s, std::vector<double> p, const std::string& name);

// The state at n equally spaced times from 0 to t_end (rkf78, rtol/atol given).
numeric::Trajectory integrate_uniform(const CompiledSystem& s, const std::vector<double>& p, const std::vector<double>& y0,
                                      double t_end, std::size_t n, double rtol = 1e-10, double atol = 1e-13,
                                      const std::string& name = "");

// Slow complex amplitude of coordinate c of a full trajectory sampled at `per_period`
// samples per period 2 pi / w:  Z = (q - i q'/w) exp(-i w t) / scale, averaged over one
// period (trapezoid rule, exact for the harmonics of w). t: the window centres.
struct Demodulated {
    std::vector<double> t;
    std::vector<cplx> z;
};
Demodulated demodulate(const numeric::Trajectory& tr, int coordinate, double w, double scale, std::size_t per_period);

// Linear interpolation in samples v (at least two) taken at equal steps over [0, 1], at
// `fraction` of the way (the samples' positions fraction * (size - 1)); past the last sample
// the last interval is extended.
double interpolate_uniform(const std::vector<double>& v, double fraction);

// Times of the local maxima of a sampled series (parabolic interpolation), ignoring
// maxima closer than `min_separation` to the previous one.
std::vector<double> maxima_times(const std::vector<double>& t, const std::vector<double>& v, double min_separation = 0);
double mean_spacing(const std::vector<double>& times);  // NaN with fewer than two

// Phase-portrait helpers on a derived planar flow.
// The largest r in (0, r_max] with f(r) = level (scan from the top, then bisection); NaN if none.
double upper_root(const std::function<double(double)>& f, double level, double r_max, int scan = 400);

// Arrows for gnuplot's `with vectors`: at the points of the polyline at the given fractions
// of its arc length, the direction of (dx, dy) = flow(x, y), of a fixed length in screen
// units (fraction `length` of the plot's width; sx, sy are the axis ranges and aspect the
// plot's height/width). Rows: x, y, dx, dy (centred on the point).
void add_arrows(DataTable& table, const Polyline& line, const std::vector<double>& fractions,
                const std::function<std::pair<double, double>(double, double)>& flow, double sx, double sy, double aspect,
                double length = 0.03);

// One arrow centred on q.
void add_arrow(DataTable& table, Point q, const std::function<std::pair<double, double>(double, double)>& flow, double sx, double sy,
               double aspect, double length = 0.03);

// Same, at the points of the polyline nearest to the given abscissae (for open curves that
// are graphs over x, e.g. R(phi)).
void add_arrows_at_x(DataTable& table, const Polyline& line, const std::vector<double>& xs,
                     const std::function<std::pair<double, double>(double, double)>& flow, double sx, double sy, double aspect,
                     double length = 0.03);

// A fast signal too dense for the plot's width: min and max in each of `bins` time bins,
// as a line through (t, min), (t, max) (what a raster image of the signal shows).
void add_minmax_bins(DataTable& table, const std::vector<double>& t, const std::vector<double>& v, int bins);

// gnuplot: x tics at multiples of pi/2 on [-pi, pi].
std::string pi_tics(const char* axis = "x");
// A number for labels, with `digits` significant digits.
std::string num(double v, int digits = 3);
// gnuplot enhanced-text escaping of a label fragment (for ^, _, @, &, {, }).
std::string esc(const std::string& s);

// ---- the paper's numbers against the tool's (FigureRecord::against_paper) ---------------

// A panel of a paper's figure: label, panel, name, system, and the caption of `label` from
// ctx.captions (empty when the source was not given: the record's `shows` says what it is).
FigureRecord paper_record(const Context& ctx, const std::string& system, const std::string& label, const std::string& panel,
                          const std::string& name);

// Appends one comparison to record.against_paper.
void compare(FigureRecord& record, const std::string& quantity, const std::string& paper, const std::string& measured, bool agrees);
// Whether `measured` rounds to the number the paper prints, to its last printed digit:
// "0.013" to 1e-3, "8.16e-3" to 1e-5, "350" to 10, "200" and "100" to 100 (trailing zeros
// of an integer are not digits). False when `paper` is not a number.
bool agrees_to_printed(double measured, const std::string& paper);
// Whether a / b - 1 is within rel (for the paper's qualitative "≈", "scales as", ...).
bool within(double a, double b, double rel);
nlohmann::json to_json(const PaperComparison& c);

// Writes NAME.json (the record as JSON) and NAME.gp (at ctx's size and formats); fills
// record.files (the images, the sidecar, the script, each data file and its .csv).
void finish(Context& ctx, FigureRecord& record, const PlotScript& script, const std::vector<std::string>& data_files);
nlohmann::json to_json(const FigureRecord& r);
void write_sidecar(Context& ctx, const FigureRecord& record);  // NAME.json only
// Renders one figure with gnuplot when options.render, recording the outcome (`rendered`, the
// message) in the record and its sidecar.
void render_one(Context& ctx, FigureRecord& record, const FiguresOptions& options);

// Seconds of wall time since `start` (FigureRecord::compute_s).
double seconds_since(std::chrono::steady_clock::time_point start);
// The end of a panel: compute_s since `start`, finish(), and "figures: NAME done" to the progress.
void finish_panel(Context& ctx, FigureRecord& record, const PlotScript& script, const std::vector<std::string>& data_files,
                  std::chrono::steady_clock::time_point start);

// ---- gnuplot script pieces ----------------------------------------------------------------

// A panel's data file, quoted for gnuplot: "data/NAME_SUFFIX.dat".
std::string quoted_panel_data(const std::string& name, const std::string& suffix);
// The arrows of add_arrows (columns x, y, dx, dy) of a quoted data file, in `colour`, untitled.
std::string arrows_plot(const std::string& quoted_file, const std::string& colour);
// Points of a quoted data file as dots of `colour` ringed in black; sizes and title
// (quoted for gnuplot) as they are to be printed.
std::string ringed_points_plot(const std::string& quoted_file, const std::string& ring_size, const std::string& dot_size,
                               const std::string& colour, const std::string& quoted_title);
// Writes the plot command: "plot " and the plots, one a line (continued with a backslash).
void write_plot_command(std::ostream& gp, const std::vector<std::string>& plots);
// The axes of a plot in the polar plane: the labels phase phi and amplitude R, x over
// [-pi, pi] with pi_tics(), y over [y0, y1].
void write_phase_plane_axes(std::ostream& gp, double y0, double y1);

// ---- phase portraits as level curves of an invariant --------------------------------------

struct PortraitInput {
    std::function<double(double, double)> invariant;                     // f(x, y)
    std::function<std::pair<double, double>(double, double)> flow;       // (dx/dT, dy/dT)
    double x0 = -3.141592653589793, x1 = 3.141592653589793, y0 = 0, y1 = 1;
    int nx = 481, ny = 321;
    std::vector<double> levels;             // ordinary trajectories
    std::vector<double> separatrix_levels;  // drawn in red
    std::vector<double> highlight_levels;   // drawn apart (e.g. the green trajectory)
    double aspect = 0.62;                   // plot height / width, for the arrows
};

struct LevelCurve {
    double level = 0;
    Polyline line;
};

struct PortraitCurves {
    std::vector<LevelCurve> closed, open, separatrix, highlight;
    Grid grid;
};

// Contours of the invariant at the levels, classified by shape: closed loops and open
// curves (ending on the border); separatrix and highlighted levels kept apart.
PortraitCurves trace_portrait(const PortraitInput& in);

// Writes STEM_{closed,open,sep,hl}.dat and STEM_arrows_{...}.dat (arrows at 30% and 70% of
// each curve's length, direction from the flow); returns the files written (names only).
std::vector<std::string> write_portrait(const fs::path& data_dir, const std::string& stem, const PortraitInput& in,
                                        const PortraitCurves& curves);

// The lowest and highest level of the curves (1e300, -1e300 when there are none).
std::pair<double, double> level_range(const std::vector<LevelCurve>& curves);
// The same for a sidecar: [lowest, highest], null when there are no curves.
nlohmann::json level_range_json(const std::vector<LevelCurve>& curves);
// "no closed curve", or "3 closed curves, H in [lo, hi]" (kind "closed", invariant "H").
std::string level_curves_text(const std::vector<LevelCurve>& curves, const std::string& kind, const std::string& invariant);
// Appends `level` unless it is within 1e-12 of one already there (saddles on one separatrix).
void add_distinct_level(std::vector<double>& levels, double level);
// The plots of write_portrait's curves and their arrows: open (black) and closed (blue),
// line width 1.2, and the separatrix (red) with `separatrix_style` (its width and title).
void add_portrait_curve_plots(std::vector<std::string>& plots, const std::string& name, const PortraitCurves& curves,
                              const std::string& separatrix_style);

// Levels from seed points: the invariant at each seed, sorted, with levels closer than
// `min_gap` (relative to their range) to each other or to an `avoid` level dropped.
std::vector<double> seed_levels(const std::function<double(double, double)>& f, const std::vector<Point>& seeds,
                                const std::vector<double>& avoid, double min_gap);

// ---- the systems -------------------------------------------------------------------------
// The figures of a paper's systems come from drivers (FiguresOptions::drivers, e.g.
// paper/figures/paper_figures.h); any other spec gets these.

// Any other spec: a phase portrait when the slow flow has one amplitude and a Hamiltonian.
// Returns false (nothing added) otherwise, with the reason.
bool generic_tasks(const SystemModel& m, std::vector<Task>& tasks, std::string& why_not);

// Floquet charts (numeric/floquet.h), with the derived tongue of the amplitude equations
// overlaid: tongue_lower/upper in the row parameter as functions of eps.
struct FloquetPlot {
    std::string system;
    floquet::Family family;  // the linearised equation (its asymptotic tongue is replaced by the one below)
    std::string name;    // file stem
    std::string parameter_label;  // gnuplot text for the row axis
    std::string tongue_text;      // how the asymptotic tongue was obtained (for the key)
    std::function<double(double)> tongue_lower, tongue_upper;
    double p_min = -1, p_max = 1, eps_min = 0, eps_max = 1;
    int grid = 200;
    std::string reference_text;   // a known next-order correction of the edges, if any
    std::function<double(double)> reference_lower, reference_upper;  // the edges' gap, predicted
    double centre = 0;                 // the derived tongue's centre (its parameter at eps -> 0)
    double growth_centre = 0;          // the amplitude equation's growth rate there, sqrt(-det)
    double time_power = 1;             // the slow time T_k of the amplitude equation
    std::string display;               // the linearised equation, for the title (gnuplot text)
    std::string eps_label = "forcing ε (dimensionless)";
    std::string extra_text;            // another boundary to draw, p = extra_line(eps)
    std::function<double(double)> extra_line;
};
std::vector<FigureRecord> floquet_figures(Context& ctx, const FloquetPlot& plot);

}  // namespace secular::figures::detail
