#!/usr/bin/env python3
"""secular.derive against OSCILATE in one Python process (issue 26, part 3).

    OSCILATE_SRC=/path/to/OSCILATE bench/oscilate_inprocess.py [--repeats N] [--budget S] [--cases a,b]
    bench/run.sh inprocess                    # builds the module, then runs this

The CLI's ratio at order one is mostly process start-up (secular's ~9 ms against Python's
import of SymPy); here both tools run in the same interpreter, after a warm-up, on the same
equations, to the same order, in the same scaling:

  free Duffing   u'' + u + eps u^3 = 0 to orders 1, 3, 5, 7 (bench/specs/free_duffing.yaml,
                 bench/specs/duffing_third_order.yaml, tests/specs/textbook/duffing_fifth_order.yaml,
                 bench/specs/duffing_seventh_order.yaml); OSCILATE given the same equation with
                 eps in it, omega0 = 1, nothing to scale.
  Mathieu-Duffing  x'' + x + delta x + gamma x^3 = F x cos(omega t), omega = 2 + eps sigma, to
                 order 3 (bench/specs/mathieu_duffing_third_order.yaml); OSCILATE as its example
                 examples/Duffing_parametric.py sets it up (fF = x, ratio_omegaMMS = 2,
                 scale_parameters with delta, gamma and F at eps).

What is timed: secular, `secular.derive(secular.load(spec))` with every section read as SymPy
objects (amplitude equations and corrections; a section is converted when first read), and
beside it the amplitude equations alone; OSCILATE, from Dynamical_system to
Multiple_scales_oscillator.secular_analysis(), which gives the same things: the complex
amplitude equations D_k A = f(A, conj A) (sol.DA) and the corrections (sol.xO). Not OSCILATE's
polar form and reconstitution (apply_MMS_shared, our `analyze`), nor its plots. Before every
timed run of either tool SymPy's cache is cleared and the tool derives another, small problem
untimed (secular the forced Duffing oscillator, OSCILATE u'' + u + eps u^2 to order one): each
run is then the first derivation of its problem in a session that has used SymPy, neither
finding the previous run's results in the cache (a repeat would: secular's conversion of the
Mathieu-Duffing is 90 ms with them, 150 ms without) nor paying for refilling the cache with
SymPy's own first uses (secular's order one: 1.3 ms after the other problem, 7.8 ms straight
after the clearing). OSCILATE's progress messages go to a buffer.

The answers are compared order by order: OSCILATE's D_k A, with A_0(t_1, ...) -> A, t_k -> T_k
and its scaled parameters (\\tilde{p}) -> p, minus our dA/dTk must expand to zero. Where it does
not, the difference is tested against the commutator of the flows, D_1 g_2 - D_2 g_1 (the term
by which the classical reduction of mixed slow derivatives is off: docs/higher-orders.md).

OSCILATE is not part of secular (Apache-2.0, VinceECN/OSCILATE): OSCILATE_SRC names a checkout.
Only its derivation modules are imported (oscilate.MMS.dyn_sys, mms, mms_oscillator), not its
package __init__, which imports its plotting (numpy, matplotlib). Without OSCILATE_SRC, only
secular is timed. Exit status 0, or 1 when the answers differ by more than the commutator.
"""

import argparse
import contextlib
import importlib
import io
import os
import platform
import re
import statistics
import sys
import time
import types

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name, spec, kind, order
CASES = [
    ("free1", "bench/specs/free_duffing.yaml", "free", 1),
    ("free3", "bench/specs/duffing_third_order.yaml", "free", 3),
    ("free5", "tests/specs/textbook/duffing_fifth_order.yaml", "free", 5),
    ("free7", "bench/specs/duffing_seventh_order.yaml", "free", 7),
    ("mathieu3", "bench/specs/mathieu_duffing_third_order.yaml", "mathieu", 3),
]
TITLES = {"free": "free Duffing", "mathieu": "Mathieu-Duffing"}
PRIMER = "tests/specs/textbook/forced_duffing.yaml"  # derived untimed before each timed run (see above)


def load_oscilate(src):
    """OSCILATE's derivation modules from the checkout `src`, without its package __init__."""
    for name, sub in (("oscilate", "oscilate"), ("oscilate.MMS", os.path.join("oscilate", "MMS"))):
        package = types.ModuleType(name)
        package.__path__ = [os.path.join(src, sub)]
        sys.modules[name] = package
    modules = types.SimpleNamespace(dyn=importlib.import_module("oscilate.MMS.dyn_sys"),
                                    mms=importlib.import_module("oscilate.MMS.mms"),
                                    osc=importlib.import_module("oscilate.MMS.mms_oscillator"))
    version = "?"
    try:
        with open(os.path.join(src, "pyproject.toml"), encoding="utf-8") as f:
            found = re.search(r'^version\s*=\s*"([^"]+)"', f.read(), re.M)
            version = found.group(1) if found else version
    except OSError:
        pass
    return modules, version


def oscilate_derive(m, sympy, kind, order):
    """OSCILATE's multiple scales to `order` (Ne): the Multiple_scales_oscillator after
    secular_analysis(), whose sol.DA[0][k] is D_k A_0."""
    t = sympy.symbols("t")
    x = sympy.Function("x", real=True)(t)
    eps = sympy.symbols("epsilon", real=True, positive=True)
    one = sympy.Integer(1)
    with contextlib.redirect_stdout(io.StringIO()):
        if kind == "primer":
            dyn = m.dyn.Dynamical_system(t, x, x.diff(t, 2) + x + eps * x**2, one)
            mms = m.osc.Multiple_scales_oscillator(dyn, eps, order, one, [[], []])
        elif kind == "free":
            dyn = m.dyn.Dynamical_system(t, x, x.diff(t, 2) + x + eps * x**3, one)
            mms = m.osc.Multiple_scales_oscillator(dyn, eps, order, one, [[], []])
        else:
            delta, gamma = sympy.symbols("delta gamma", real=True)
            F = sympy.symbols("F", real=True, positive=True)
            dyn = m.dyn.Dynamical_system(t, x, x.diff(t, 2) + x + delta * x + gamma * x**3, one, F=F, fF=x)
            _, scaling = m.mms.scale_parameters((delta, gamma, F), (1, 1, 1), eps)
            mms = m.osc.Multiple_scales_oscillator(dyn, eps, order, one, scaling, ratio_omegaMMS=2)
        mms.system_t0()
        mms.sol_order_0()
        mms.secular_analysis()
    return mms


def ours_of(sympy, expr, symbols):
    """OSCILATE's expression in our symbols: A_0(t_1, ...) -> A, t_k -> T_k, \\tilde{p} -> p,
    \\sigma -> sigma."""
    from sympy.core.function import AppliedUndef
    expr = expr.replace(lambda e: isinstance(e, AppliedUndef) and e.func.__name__ == "A_0", lambda e: symbols["A"])
    mapping = {}
    for s in expr.free_symbols:
        name = s.name
        found = re.fullmatch(r"\\tilde\{(.+)\}", name)
        name = found.group(1) if found else name.lstrip("\\")
        name = re.sub(r"^t_(\d+)$", r"T\1", name)
        if name not in symbols:
            raise KeyError("OSCILATE's symbol %s has no counterpart among %s" % (s.name, sorted(symbols)))
        mapping[s] = symbols[name]
    return expr.xreplace(mapping)


def zero(sympy, e):
    e = sympy.expand(sympy.powsimp(sympy.expand(e)))
    return e == 0 or sympy.simplify(e) == 0


def compare(sympy, derivation, mms):
    """'agree' for every order, or what differs and how: a list of (order, verdict)."""
    symbols = derivation.symbols
    A = symbols["A"]
    rates = [eq.rhs for eq in derivation.amplitude_equations]
    theirs = [ours_of(sympy, e, symbols) for e in mms.sol.DA[0][1:]]
    out = []
    if len(rates) != len(theirs):
        return [(0, "secular has %d amplitude equations, OSCILATE %d" % (len(rates), len(theirs)))]
    g = rates

    def along(k, f):  # D_k f: explicit T_k dependence, then the flow g_k on A and conj(A)
        Tk = symbols["T%d" % k]
        a, b = sympy.Dummy("a"), sympy.Dummy("b")
        plain = f.subs(sympy.conjugate(A), b).subs(A, a)
        gk = g[k - 1].subs(sympy.conjugate(A), b).subs(A, a)
        gk_bar = sympy.conjugate(g[k - 1]).subs(sympy.conjugate(A), b).subs(A, a)
        d = sympy.diff(plain, Tk) + gk * sympy.diff(plain, a) + gk_bar * sympy.diff(plain, b)
        return d.subs({a: A, b: sympy.conjugate(A)})

    for k, (ours, other) in enumerate(zip(rates, theirs), start=1):
        difference = sympy.expand(other - ours)
        if zero(sympy, difference):
            out.append((k, "agree"))
            continue
        verdict = "differ"
        if k == 3 and len(g) >= 2:
            commutator = sympy.expand(along(1, g[1]) - along(2, g[0]))
            if not zero(sympy, commutator):
                ratio = sympy.simplify(difference / commutator)
                if ratio.is_number:
                    verdict = "differ by %s (D1 g2 - D2 g1), the classical reduction" % ratio
        out.append((k, verdict))
    return out


def timed(function, repeats, budget, before):
    """Times of up to `repeats` calls, each after before() (untimed), stopping once `budget`
    seconds are spent (one at least); the last result."""
    times, result, start = [], None, time.perf_counter()
    for _ in range(repeats):
        before()
        t0 = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - t0)
        if time.perf_counter() - start > budget:
            break
    return times, result


def derive_all(secular, spec):
    """secular.derive with every section read (converted to SymPy objects)."""
    d = secular.derive(secular.load(spec))
    for name in d.sections:
        getattr(d, name)
    return d


def spread(times, scale, unit):
    return "%8.*f [%.*f, %.*f] %s n=%d" % (3 if unit == "s" else 2, scale * statistics.median(times), 3 if unit == "s" else 2,
                                          scale * min(times), 3 if unit == "s" else 2, scale * max(times), unit, len(times))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=5, help="timed runs of each derivation (default 5)")
    parser.add_argument("--budget", type=float, default=60.0,
                        help="seconds after which OSCILATE's runs of one case stop repeating (default 60; one run at least)")
    parser.add_argument("--cases", default=",".join(c[0] for c in CASES), help="a comma-separated subset of " +
                        ", ".join(c[0] for c in CASES))
    parser.add_argument("--build", default=os.environ.get("BUILD_DIR", os.path.join(ROOT, "build")),
                        help="the build folder whose python/ holds `import secular` (default build/, or $BUILD_DIR)")
    args = parser.parse_args()
    wanted = args.cases.split(",")
    cases = [c for c in CASES if c[0] in wanted]
    if len(cases) != len(wanted):
        parser.error("unknown case in --cases: %s" % ", ".join(sorted(set(wanted) - {c[0] for c in CASES})))

    os.chdir(ROOT)  # the specs' paths are the source tree's
    sys.path.insert(0, os.path.join(os.path.abspath(args.build), "python"))
    try:
        import secular
    except ImportError as e:
        print("bench/oscilate_inprocess.py: cannot import secular from %s/python (%s): build the secular_python target"
              % (args.build, e), file=sys.stderr)
        return 3
    import sympy
    from sympy.core.cache import clear_cache

    src = os.environ.get("OSCILATE_SRC", "")
    oscilate = None
    if not src:
        print("OSCILATE: skipped (OSCILATE_SRC is not set: it names a checkout of github.com/VinceECN/OSCILATE); "
              "secular alone")
    elif not os.path.isfile(os.path.join(src, "oscilate", "MMS", "mms_oscillator.py")):
        print("OSCILATE: skipped (OSCILATE_SRC=%s has no oscilate/MMS/mms_oscillator.py); secular alone" % src)
    else:
        oscilate, version = load_oscilate(src)
        print("OSCILATE %s from %s" % (version, src))
    print("secular %s from %s/python; SymPy %s; Python %s; %s" % (secular.__version__, args.build, sympy.__version__,
                                                                    platform.python_version(), platform.machine()))
    print("load average: %s" % " ".join("%.2f" % x for x in os.getloadavg()))

    # warm-up: every spec derived twice, OSCILATE's order one once (imports, SymPy's first uses)
    for _, spec, kind, _ in cases:
        for _ in range(2):
            secular.derive(secular.load(spec)).amplitude_equations
    if oscilate:
        oscilate_derive(oscilate, sympy, "free", 1)

    def ours_before():
        clear_cache()
        secular.derive(secular.load(PRIMER))

    def theirs_before():
        clear_cache()
        oscilate_derive(oscilate, sympy, "primer", 1)

    print()
    header = "  %-26s %-34s %-10s" % ("case", "secular (median [min, max])", "dA/dTk only")
    if oscilate:
        header += " %-34s %7s  %s" % ("OSCILATE (median [min, max])", "ratio", "amplitude equations")
    print(header)
    status = 0
    for name, spec, kind, order in cases:
        ours_times, derivation = timed(lambda: derive_all(secular, spec), args.repeats, float("inf"), ours_before)
        alone_times, _ = timed(lambda: secular.derive(secular.load(spec)).amplitude_equations, args.repeats,
                               float("inf"), ours_before)
        line = "  %-26s %-34s %-10s" % ("%s, order %d" % (TITLES[kind], order), spread(ours_times, 1e3, "ms"),
                                        "%.2f ms" % (1e3 * statistics.median(alone_times)))
        if oscilate:
            theirs_times, mms = timed(lambda: oscilate_derive(oscilate, sympy, kind, order), args.repeats, args.budget,
                                      theirs_before)
            verdicts = compare(sympy, derivation, mms)
            ratio = statistics.median(theirs_times) / statistics.median(ours_times)
            said = ", ".join("T%d %s" % (k, v) for k, v in verdicts)
            if all(v == "agree" for _, v in verdicts):
                said = "agree (T1 to T%d)" % order
            if any(v == "differ" or k == 0 for k, v in verdicts):
                status = 1
            line += " %-34s %6.0fx  %s" % (spread(theirs_times, 1, "s"), ratio, said)
        print(line, flush=True)
    print()
    if oscilate:
        print("ratio: OSCILATE's median over secular's (every section read).")
    print("load average: %s" % " ".join("%.2f" % x for x in os.getloadavg()))
    return status


if __name__ == "__main__":
    sys.exit(main())
