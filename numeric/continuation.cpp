#include "numeric/continuation.h"

#include "io/text.h"
#include "symbolic/analysis/analysis.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace secular::numeric {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// F and its Jacobian on z = (x, p), counted.
class Curve {
public:
    Curve(const ContinuationProblem& problem, const ContinuationOptions& options)
        : pb_(problem), opt_(options), m_(problem.dim), jx_(m_ * m_), jp_(m_) {}

    [[nodiscard]] std::size_t m() const { return m_; }
    [[nodiscard]] const ContinuationOptions& options() const { return opt_; }
    std::size_t solves = 0;

    VectorXd f(const VectorXd& z) const {
        VectorXd out(static_cast<Eigen::Index>(m_));
        pb_.residual(z.data(), z[last()], out.data());
        return out;
    }
    // m x (m + 1): [dF/dx  dF/dp].
    MatrixXd jacobian(const VectorXd& z) const {
        pb_.jacobian(z.data(), z[last()], jx_.data(), jp_.data());
        MatrixXd j(last(), last() + 1);
        for (Eigen::Index r = 0; r < last(); ++r) {
            for (Eigen::Index c = 0; c < last(); ++c) j(r, c) = jx_[static_cast<std::size_t>(r) * m_ + static_cast<std::size_t>(c)];
            j(r, last()) = jp_[static_cast<std::size_t>(r)];
        }
        return j;
    }
    [[nodiscard]] Eigen::Index last() const { return static_cast<Eigen::Index>(m_); }

    // Damped Newton in x at fixed p; false when it does not converge or dF/dx is singular.
    bool root(VectorXd& x, double p) {
        ++solves;
        VectorXd z(last() + 1);
        z << x, p;
        VectorXd fz = f(z);
        for (int it = 0; it < 60; ++it) {
            const MatrixXd j = jacobian(z).leftCols(last());
            const Eigen::PartialPivLU<MatrixXd> lu(j);
            if (!(std::abs(lu.determinant()) > 1e-300)) return false;
            const VectorXd dx = -lu.solve(fz);
            if (!dx.allFinite()) return false;
            if (dx.norm() < opt_.tol * (1 + z.head(last()).norm())) {
                x = z.head(last()) + dx;
                return x.allFinite();
            }
            // Backtrack on |F| so that far starts do not fly off.
            double lambda = 1;
            VectorXd trial = z;
            VectorXd ft;
            for (; lambda > 1e-4; lambda /= 2) {
                trial.head(last()) = z.head(last()) + lambda * dx;
                ft = f(trial);
                if (ft.allFinite() && ft.norm() <= (1 - lambda / 4) * fz.norm()) break;
            }
            if (lambda <= 1e-4) return false;
            z = trial;
            fz = ft;
        }
        return false;
    }

    // Newton on F(z) = 0, t.(z - anchor) = s, from anchor + s t. Rejects a correction that
    // leaves the neighbourhood of the prediction (it would jump to another curve).
    bool correct(const VectorXd& anchor, const VectorXd& t, double s, VectorXd& z, int& iterations) {
        ++solves;
        const VectorXd predicted = anchor + s * t;
        z = predicted;
        MatrixXd a(last() + 1, last() + 1);
        VectorXd rhs(last() + 1);
        for (int it = 0; it < 12; ++it) {
            a.topRows(last()) = jacobian(z);
            a.row(last()) = t.transpose();
            rhs.head(last()) = -f(z);
            rhs[last()] = -(t.dot(z - anchor) - s);
            const VectorXd dz = a.partialPivLu().solve(rhs);
            if (!dz.allFinite()) return false;
            z += dz;
            if ((z - predicted).norm() > std::max(std::abs(s), 1e-9)) return false;
            if (dz.norm() < opt_.tol * (1 + z.norm())) {
                iterations = it + 1;
                return true;
            }
        }
        return false;
    }

    // The unit tangent at z oriented along `along`: [J; along^T] v = e_last.
    VectorXd tangent(const VectorXd& z, const VectorXd& along) const {
        MatrixXd a(last() + 1, last() + 1);
        a.topRows(last()) = jacobian(z);
        a.row(last()) = along.transpose();
        VectorXd e = VectorXd::Zero(last() + 1);
        e[last()] = 1;
        VectorXd v = a.partialPivLu().solve(e);
        return v / v.norm();
    }

private:
    const ContinuationProblem& pb_;
    const ContinuationOptions& opt_;
    std::size_t m_;
    mutable std::vector<double> jx_, jp_;
};

// The stability of a point from the eigenvalues of dF/dx, by the one classifier of fixed
// points (symbolic/analysis/analysis.h): a centre or a degenerate point is neither.
void classify(const Curve& c, CurvePoint& pt) {
    VectorXd z(c.last() + 1);
    z << pt.x, pt.p;
    const MatrixXd j = c.jacobian(z).leftCols(c.last());
    const Eigen::EigenSolver<MatrixXd> es(j, false);
    pt.eigenvalues.clear();
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) pt.eigenvalues.push_back(es.eigenvalues()[i]);
    const std::optional<bool> stable = is_stable(fixed_point_type(pt.eigenvalues));
    pt.stability = stable ? (*stable ? 1 : -1) : 0;
}

double max_real(const Curve& c, const VectorXd& z) {
    const Eigen::EigenSolver<MatrixXd> es(c.jacobian(z).leftCols(c.last()), false);
    double top = -INFINITY;
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) top = std::max(top, es.eigenvalues()[i].real());
    return top;
}

struct Crossing {
    int sample;
    VectorXd x;
};

// The parameter values searched for start roots: the ends and evenly spaced interior ones.
std::vector<double> sample_values(const ContinuationOptions& o) {
    std::vector<double> v;
    const int n = std::max(2, o.samples);
    for (int i = 0; i < n; ++i) v.push_back(o.lo + (o.hi - o.lo) * i / (n - 1));
    return v;
}

// Bisection on s in (0, s1) for a sign change of g at the point of the curve on the plane
// t.(z - anchor) = s; the point found, or false.
template <class G>
bool refine(Curve& c, const VectorXd& anchor, const VectorXd& t, double s1, G g, VectorXd& found) {
    double lo = 0, hi = s1;
    const double g_lo = g(anchor, t);
    VectorXd z;
    int iterations = 0;
    for (int it = 0; it < 60 && hi - lo > 1e-14 * (1 + std::abs(s1)); ++it) {
        const double mid = 0.5 * (lo + hi);
        if (!c.correct(anchor, t, mid, z, iterations)) return false;
        const double gm = g(z, c.tangent(z, t));
        if ((gm > 0) == (g_lo > 0)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    if (!c.correct(anchor, t, 0.5 * (lo + hi), z, iterations)) return false;
    found = z;
    return true;
}

struct Traced {
    std::vector<VectorXd> z, t;
    bool closed = false;
};

class Tracer {
public:
    Tracer(Curve& c, const std::vector<double>& samples, std::vector<Crossing>& crossings, std::vector<std::string>& notes)
        : c_(c), samples_(samples), crossings_(crossings), notes_(notes) {
        const auto& o = c.options();
        h_max_ = o.h_max > 0 ? o.h_max : (o.hi - o.lo) / 60;
    }

    // One direction from (z0, t0) until the curve leaves the range, closes, or diverges.
    Traced run(const VectorXd& z0, const VectorXd& t0) {
        const auto& o = c_.options();
        const Eigen::Index m = c_.last();
        Traced out;
        out.z.push_back(z0);
        out.t.push_back(t0);
        VectorXd z = z0, t = t0;
        double h = h_max_ / 8, travelled = 0;
        while (out.z.size() < o.max_points) {
            VectorXd next;
            int iterations = 0;
            bool ok = c_.correct(z, t, h, next, iterations);
            VectorXd tn;
            if (ok) {
                tn = c_.tangent(next, t);
                ok = tn.allFinite() && tn.dot(t) > 0.97;  // resolve the curvature (and the folds)
            }
            if (!ok) {
                h /= 2;
                if (h < 1e-9 * h_max_) {
                    notes_.push_back("a curve stopped at " + where(z) + ": the step size fell below " + text::number(h));
                    return out;
                }
                continue;
            }
            record_crossings(z, t, next);
            if (next[m] < o.lo || next[m] > o.hi) {
                clip(z, next, out);
                return out;
            }
            travelled += (next - z).norm();
            z = next;
            t = tn;
            out.z.push_back(z);
            out.t.push_back(t);
            if (o.inside && !o.inside(z.head(m), z[m])) return out;
            if (iterations <= 3) h = std::min(1.4 * h, h_max_);
            if (travelled > 3 * h_max_ && (z - z0).norm() < std::max(h, 1e-6 * h_max_)) {
                out.z.push_back(z0);
                out.t.push_back(t0);
                out.closed = true;
                return out;
            }
            if (z.head(m).norm() > 1e6 * o.scale) {
                notes_.push_back("a curve diverges: |x| > " + text::number(1e6 * o.scale) + " at " + where(z));
                return out;
            }
        }
        notes_.push_back("a curve stopped after " + std::to_string(o.max_points) + " points at " + where(z));
        return out;
    }

private:
    std::string where(const VectorXd& z) const { return "p = " + text::number(z[c_.last()]); }

    // Where a step passes a sample value, the root there on this curve, so that start roots on
    // it are recognised. Found by bisection along the curve (the corrector keeps to it): a Newton
    // solve at fixed p from the interpolated state may fall onto another root near a fold, and
    // the curve was then traced twice (forced Duffing at mu = 0.05, k = 0.2: every branch and
    // fold listed twice).
    void record_crossings(const VectorXd& a, const VectorXd& t, const VectorXd& b) {
        const Eigen::Index m = c_.last();
        const double pa = a[m], pb = b[m];
        if (pa == pb) return;
        const double s1 = t.dot(b - a);
        for (std::size_t i = 0; i < samples_.size(); ++i) {
            const double s = samples_[i];
            if (s < std::min(pa, pb) || s > std::max(pa, pb)) continue;
            VectorXd x;
            if (s == pa) {
                x = a.head(m);
            } else if (s == pb) {
                x = b.head(m);
            } else {
                VectorXd found;
                const auto g = [m, s](const VectorXd& z, const VectorXd&) { return z[m] - s; };
                if (refine(c_, a, t, s1, g, found)) {
                    x = found.head(m);
                } else {
                    x = a.head(m) + (s - pa) / (pb - pa) * (b.head(m) - a.head(m));
                }
            }
            if (c_.root(x, s)) crossings_.push_back({static_cast<int>(i), x});
        }
    }

    // The last step left the range: end the curve on the boundary.
    void clip(const VectorXd& a, const VectorXd& b, Traced& out) {
        const auto& o = c_.options();
        const Eigen::Index m = c_.last();
        const double edge = b[m] > o.hi ? o.hi : o.lo;
        VectorXd x = a.head(m) + (edge - a[m]) / (b[m] - a[m]) * (b.head(m) - a.head(m));
        if (!c_.root(x, edge)) return;
        VectorXd z(m + 1);
        z << x, edge;
        if ((z - a).norm() < 1e-10 * (1 + a.norm())) return;  // started on the boundary
        out.z.push_back(z);
        out.t.push_back(c_.tangent(z, out.t.back()));
    }

    Curve& c_;
    const std::vector<double>& samples_;
    std::vector<Crossing>& crossings_;
    std::vector<std::string>& notes_;
    double h_max_ = 0;
};

CurvePoint make_point(const Curve& c, const VectorXd& z, const VectorXd& t) {
    CurvePoint pt;
    pt.x = z.head(c.last());
    pt.p = z[c.last()];
    pt.tangent_p = t[c.last()];
    classify(c, pt);
    return pt;
}

// Folds and changes of stability between neighbouring points, refined and inserted as boundaries.
std::vector<CurvePoint> with_boundaries(Curve& c, const Traced& tr, std::vector<Fold>& folds) {
    const Eigen::Index m = c.last();
    std::vector<CurvePoint> out;
    for (std::size_t k = 0; k < tr.z.size(); ++k) {
        CurvePoint here = make_point(c, tr.z[k], tr.t[k]);
        if (!out.empty()) {
            const CurvePoint& prev = out.back();
            const VectorXd& a = tr.z[k - 1];
            const VectorXd& t = tr.t[k - 1];
            const double s1 = t.dot(tr.z[k] - a);
            VectorXd found;
            if (prev.tangent_p * here.tangent_p < 0) {
                const auto dp = [m](const VectorXd&, const VectorXd& tz) { return tz[m]; };
                if (refine(c, a, t, s1, dp, found)) {
                    CurvePoint fp = make_point(c, found, c.tangent(found, t));
                    fp.boundary = true;
                    folds.push_back({fp.p, fp.x});
                    out.push_back(fp);
                }
            } else if (!prev.boundary && prev.stability != 0 && here.stability != 0 && prev.stability != here.stability) {
                const auto re = [&c](const VectorXd& z, const VectorXd&) { return max_real(c, z); };
                if (refine(c, a, t, s1, re, found)) {
                    CurvePoint bp = make_point(c, found, c.tangent(found, t));
                    bp.boundary = true;
                    bp.stability = 0;
                    out.push_back(bp);
                }
            }
        }
        out.push_back(here);
    }
    return out;
}

// Consecutive points of one stability; a boundary point belongs to both of its segments.
std::vector<Segment> split(const std::vector<CurvePoint>& points) {
    std::vector<Segment> out;
    Segment cur;
    bool has_interior = false;
    const auto close = [&](Segment next) {
        if (has_interior && cur.points.size() >= 2) out.push_back(std::move(cur));
        cur = std::move(next);
        has_interior = false;
    };
    for (const auto& pt : points) {
        if (pt.boundary) {
            cur.points.push_back(pt);
            Segment next;
            next.points.push_back(pt);
            close(std::move(next));
            continue;
        }
        if (has_interior && pt.stability != cur.stability) {
            // An unrefined change: the two segments share the last point.
            Segment next;
            next.points.push_back(cur.points.back());
            next.points.back().boundary = true;
            close(std::move(next));
        }
        if (!has_interior) cur.stability = pt.stability;
        has_interior = true;
        cur.points.push_back(pt);
    }
    close({});
    return out;
}

void check(const ContinuationProblem& problem, const ContinuationOptions& o) {
    if (problem.dim == 0 || !problem.residual || !problem.jacobian) throw std::invalid_argument("continuation: an empty problem");
    if (!std::isfinite(o.lo) || !std::isfinite(o.hi) || !(o.lo < o.hi))
        throw std::invalid_argument("continuation: the range [" + text::number(o.lo) + ", " + text::number(o.hi) + "] is empty or not finite");
    if (!(o.scale > 0) || !std::isfinite(o.scale)) throw std::invalid_argument("continuation: the scale must be positive");
}

std::vector<VectorXd> roots(Curve& c, double p) {
    const auto& o = c.options();
    const Eigen::Index m = c.last();
    std::mt19937 gen(20240611);  // the same starts on every run
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> decades(-3, 2);
    std::vector<VectorXd> found;
    for (int i = 0; i < o.starts; ++i) {
        VectorXd x = VectorXd::Zero(m);
        if (i > 0) {
            for (Eigen::Index k = 0; k < m; ++k) x[k] = normal(gen);
            x *= o.scale * std::pow(10.0, decades(gen)) / x.norm();
        }
        if (!c.root(x, p)) continue;
        const bool known = std::any_of(found.begin(), found.end(), [&](const VectorXd& r) { return (r - x).norm() < 1e-6 * (1 + r.norm()); });
        if (!known) found.push_back(x);
    }
    return found;
}

}  // namespace

bool solve_at(const ContinuationProblem& problem, double p, VectorXd& x, const ContinuationOptions& options) {
    check(problem, options);
    Curve c(problem, options);
    return c.root(x, p);
}

std::vector<VectorXd> roots_at(const ContinuationProblem& problem, double p, const ContinuationOptions& options) {
    check(problem, options);
    Curve c(problem, options);
    return roots(c, p);
}

ContinuationResult continue_solutions(const ContinuationProblem& problem, const ContinuationOptions& options) {
    check(problem, options);
    Curve c(problem, options);
    ContinuationResult out;
    const Eigen::Index m = c.last();
    const std::vector<double> samples = sample_values(options);
    std::vector<Crossing> crossings;
    Tracer tracer(c, samples, crossings, out.notes);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        std::vector<VectorXd> starts;
        if (options.starts_at) {
            for (VectorXd x : options.starts_at(samples[i])) {
                if (x.size() == m && c.root(x, samples[i])) starts.push_back(x);
            }
        } else {
            starts = roots(c, samples[i]);
        }
        for (const VectorXd& x : starts) {
            const bool traced = std::any_of(crossings.begin(), crossings.end(), [&](const Crossing& k) {
                return k.sample == static_cast<int>(i) && (k.x - x).norm() < 1e-6 * (1 + x.norm());
            });
            if (traced) continue;
            VectorXd z0(m + 1);
            z0 << x, samples[i];
            crossings.push_back({static_cast<int>(i), x});
            // The null vector of [dF/dx dF/dp]; a second one means a continuum of solutions
            // (e.g. a circle of fixed points of a phase-invariant flow), not a curve.
            const Eigen::JacobiSVD<MatrixXd> svd(c.jacobian(z0), Eigen::ComputeFullV);
            const auto& sv = svd.singularValues();
            if (sv[m - 1] < 1e-9 * std::max(1.0, sv[0])) {
                out.notes.push_back("the solution at p = " + text::number(samples[i]) +
                                    " is not on a single curve (dF/d(x,p) has rank < " + std::to_string(m) + "): not traced");
                continue;
            }
            VectorXd t0 = svd.matrixV().col(m);
            if (t0[m] < 0) t0 = -t0;
            Traced forward = tracer.run(z0, t0);
            Traced whole;
            if (forward.closed) {
                whole = std::move(forward);
            } else {
                const Traced backward = tracer.run(z0, -t0);
                for (std::size_t k = backward.z.size(); k-- > 1;) {
                    whole.z.push_back(backward.z[k]);
                    whole.t.push_back(-backward.t[k]);
                }
                whole.z.insert(whole.z.end(), forward.z.begin(), forward.z.end());
                whole.t.insert(whole.t.end(), forward.t.begin(), forward.t.end());
            }
            ++out.curves;
            for (auto& s : split(with_boundaries(c, whole, out.folds))) out.segments.push_back(std::move(s));
        }
    }
    // A fold met twice (a curve traced again from a start root not recognised as on it) is one
    // fold: within fold_merge_tolerance of another in (x, p), relative to 1 + |(x, p)|.
    std::vector<Fold> folds;
    for (auto& f : out.folds) {
        const bool known = std::any_of(folds.begin(), folds.end(), [&f](const Fold& g) {
            const double size = 1 + std::hypot(g.x.norm(), g.p);
            return std::hypot((f.x - g.x).norm(), f.p - g.p) <= fold_merge_tolerance * size;
        });
        if (!known) folds.push_back(std::move(f));
    }
    out.folds = std::move(folds);
    out.newton_solves = c.solves;
    return out;
}

}  // namespace secular::numeric
