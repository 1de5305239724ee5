"""secular from Python: the method of multiple scales, checked symbolically and numerically.

A thin layer over the library the `secular` command uses (the _secular extension, built
with pybind11 by the project's CMake build into build/python/):

    >>> import secular
    >>> s = secular.load("tests/specs/textbook/forced_duffing.yaml")
    >>> d = secular.derive(s)
    >>> d.amplitude_equations[0]          # a sympy.Eq: Eq(Derivative(A, T1), ...)
    >>> a = secular.analyze(s)
    >>> a.frequency_response[0]           # Eq(relation, 0)
    >>> run = secular.simulate(s, eps=0.1)
    >>> run.t, run["u"], run.final         # numpy arrays when numpy is installed, else lists
    >>> r = secular.response(s, "sigma", -1, 3)
    >>> r.branches[0].parameter, r.branches[0].amplitude, r.branches[0].stable, r.folds, r.backbone, r.peak
    >>> secular.compare(s, handwritten="my_rhs.cpp").agree

Expressions are SymPy objects: the engine prints them with its SymPy print context (the
text of `secular derive --format sympy`) and they are sympified here with the symbols
declared as the engine declares them (parameters and times real, amplitudes complex).
"""

import builtins as _builtins
import json as _json
import types as _types

import sympy as _sympy
from sympy.parsing.sympy_parser import convert_xor as _convert_xor
from sympy.parsing.sympy_parser import parse_expr as _parse_expr
from sympy.parsing.sympy_parser import standard_transformations as _standard_transformations

from . import _secular
from ._secular import Study

try:
    import numpy as _numpy
except ImportError:  # time series stay lists
    _numpy = None

__all__ = ["Study", "load", "derive", "analyze", "certify", "simulate", "response", "compare", "Derivation", "Analysis",
           "Simulation", "Response", "Curve", "Comparison"]
__version__ = _secular.version


def load(path, max_order_seconds=60.0):
    """Load and validate a spec (YAML); a bad spec raises ValueError with the CLI's message.

    A derivation of the study stops with ValueError at an order that takes longer than
    max_order_seconds (0: no limit), as `secular --max-order-seconds` does."""
    return _secular.load(str(path), float(max_order_seconds))


def _namespace(symbols):
    names = {}
    for name, identifier, real in symbols:
        names[identifier] = _sympy.Symbol(name, real=True) if real else _sympy.Symbol(name)
    return names


def _parser_globals():
    """The namespace parse_expr builds for itself on every call that brings none (`from sympy
    import *`, Python's builtin functions, max and min as Max and Min): built once here, as the
    import it runs was half of the conversion's time."""
    names = {}
    exec("from sympy import *", names)
    names.update((k, v) for k, v in vars(_builtins).items() if isinstance(v, _types.BuiltinFunctionType))
    names["max"], names["min"] = _sympy.Max, _sympy.Min
    return names


_PARSER_GLOBALS = _parser_globals()
_TRANSFORMATIONS = _standard_transformations + (_convert_xor,)  # what sympify(text) applies


def _sympify(text, names):
    """sympify(text, locals=names), the same expression, faster. The engine's SymPy text is
    Python that SymPy evaluates as it is (rationals are Rational(p, q), never p/q; the SymPy
    export is run as a script), so it is evaluated directly, 10 to 20 times faster than through
    parse_expr's tokenizer. Not a text with a float: parse_expr gives 0.1 the precision of its
    digits (60 bits for 17), Python's float 53; nor a name outside the table: parse_expr makes
    it a Symbol."""
    if not text:
        return None
    if "." not in text:
        try:
            return _sympy.sympify(eval(text, _PARSER_GLOBALS, names))  # noqa: S307 (the engine's own text)
        except Exception:  # noqa: BLE001 (parse_expr below says what is wrong, or reads it)
            pass
    return _parse_expr(text, local_dict=names, global_dict=_PARSER_GLOBALS, transformations=_TRANSFORMATIONS)


def _value(value, names):
    """A record's value: ("ex", text) a SymPy expression, ("ge", text) the condition text >= 0,
    lists and dicts converted item by item, str, bool, None and int as they are."""
    if isinstance(value, tuple):
        kind, text = value
        expression = _sympify(text, names)
        return _sympy.Ge(expression, 0, evaluate=False) if kind == "ge" else expression
    if isinstance(value, list):
        return [_value(v, names) for v in value]
    if isinstance(value, dict):
        return {k: _value(v, names) for k, v in value.items()}
    return value


def _entry(entry, names):
    kind = entry["kind"]
    value = _sympify(entry["value"], names)
    if kind == "derivative":
        lhs = _sympy.Derivative(_sympify(entry["variable"], names), _sympify(entry["time"], names))
        return _sympy.Eq(lhs, value, evaluate=False)
    if kind == "assignment":
        variable = _sympify(entry["variable"], names)
        return value if variable is None else _sympy.Eq(variable, value, evaluate=False)
    if kind == "equation":
        return _sympy.Eq(value, 0, evaluate=False)
    if kind == "interval":
        interval = {"parameter": _sympify(entry["variable"], names), "about": entry["key"], "lower": value,
                    "upper": _sympify(entry["upper"], names)}
        interval.update((key, _value(v, names)) for key, v in entry["fields"])
        return interval
    if kind == "value":
        return _value(entry["data"], names)
    return {key: _value(v, names) for key, v in entry["fields"]}


class _Document:
    """Sections as attributes: lists, or dicts by name where the JSON has a map. A section's
    expressions become SymPy objects when it is first read: who wants the amplitude equations
    does not wait for the corrections (most of the text at high orders)."""

    def __init__(self, data, json_text):
        self.symbols = _namespace(data["symbols"])
        self.title = data["title"]
        self._unread = {section["name"]: section for section in data["sections"]}
        self.sections = list(self._unread)
        self.json = _json.loads(json_text)

    def __getattr__(self, name):  # only for what is not an attribute yet: a section not read
        unread = self.__dict__.get("_unread", {})
        if name not in unread:
            raise AttributeError("%r object has no attribute %r" % (type(self).__name__, name))
        section = unread[name]  # left there: a copy of the document shares the dict
        entries = [(e["key"], _entry(e, self.symbols)) for e in section["entries"]]
        if section.get("single"):
            value = entries[0][1] if entries else None
        else:
            value = dict(entries) if section["keyed"] else [v for _, v in entries]
        setattr(self, name, value)
        return value

    def __repr__(self):
        return "<secular.%s %s: %s>" % (type(self).__name__, self.title, ", ".join(self.sections))


class Derivation(_Document):
    """amplitude_equations (list of Eq(Derivative(A, Tk), rhs)), rotor_rates, corrections and
    leading (dicts of Eq by name), json (what `secular derive --format json` prints), text, latex."""

    def __init__(self, data, study):
        super().__init__(data["document"], data["json"])
        self._study = study
        self._text = self._latex = None

    @property
    def text(self):
        """What `secular derive` prints (made when first read)."""
        if self._text is None:
            self._text = _secular.derive_text(self._study)
        return self._text

    @property
    def latex(self):
        """What `secular derive --format latex` prints (made when first read)."""
        if self._latex is None:
            self._latex = _secular.derive_latex(self._study)
        return self._latex


class Analysis(_Document):
    """Every key of `secular analyze --format json`, with SymPy expressions:

    flow, real_states, real_states_polar, autonomous, polar, reduced (lists of Eq), invariants
    (dict of Eq) and invariant_origins (dict of {origin, conserved}); fixed_points (dicts:
    values, conditions (Ge(c, 0)), jacobian, trace, determinant, classification, type, stable
    (True/False/None), eigenvalues, at; of a flow of several amplitudes also kind, copies,
    note); pitchforks (dicts: parameter, threshold, saturation, semi_trivial_amplitude, ...,
    their values); limit_cycles (dicts: amplitude, stable, frequency,
    orders, radius, radius_series, exponent, conditions); frequency_response (dicts:
    parameter, amplitude, coordinate, amplitude_scale, relation (= 0), backbone, peak, folds,
    at, note); tongues (dicts: parameter, about, lower, upper, determinant, trace, steps,
    reconstituted); rotating_frame, unsolved, reconstituted, timescale, notes; json, text."""

    def __init__(self, data):
        super().__init__(data["document"], data["json"])
        self.text = data["text"]


def derive(study):
    """The amplitude equations and corrections of a loaded spec, as a Derivation."""
    return Derivation(_secular.derive(study), study)


def analyze(study):
    """Polar form, invariants, fixed points, frequency response, limit cycles, tongues."""
    return Analysis(_secular.analyze(study))


def certify(study, eps=()):
    """The certification (what `secular certify --json` writes), as a dict; `eps` overrides
    the spec's list."""
    # A certification fits an order through several eps: a lone number is a mistake, said as
    # the CLI's --eps says it, not a TypeError from the iteration below.
    if isinstance(eps, (int, float)):
        raise ValueError("eps: a list of at least two values, got the number %r" % (eps,))
    return _json.loads(_secular.certify(study, [float(e) for e in eps]))


def _series(values):
    return _numpy.asarray(values) if _numpy is not None else list(values)


class Simulation:
    """A run of the full equations: t, and one series per name (coordinates and their
    diff(q,t)) by run[name]; final (the state at t_end) and stats."""

    def __init__(self, data):
        self.names = list(data["names"][1:])
        columns = data["columns"]
        self.t = _series(columns[0])
        self.series = {name: _series(column) for name, column in zip(self.names, columns[1:])}
        self.final = {name: column[-1] for name, column in zip(self.names, columns[1:]) if column}
        self.stats = dict(data["stats"])
        self.energy_drift = data.get("energy_drift")

    def __getitem__(self, name):
        return self.series[name]

    def __len__(self):
        return len(self.t)

    def __repr__(self):
        return "<secular.Simulation %d samples of %s to t = %g>" % (len(self), ", ".join(self.names), self.t[-1])


def simulate(study, eps=None, set=None, initial=None, t_end=None, rtol=1e-10, atol=1e-12, samples=0, method="auto",
             seed_amplitude=None, seed=None):
    """Integrate the full equations (as `secular simulate`): `set` a dict or list of P=V,
    `initial` a dict or list of Q=V (initial conditions default to the spec's certify section);
    `seed_amplitude` adds a seed perturbation of that Euclidean norm to the initial state, in
    a random direction that `seed` (a whole number, default 1) fixes: the same seed, the same
    run, the CLI's (`--seed-amplitude A --seed N`)."""

    def assignments(values):
        if values is None:
            return []
        if isinstance(values, dict):
            return ["%s=%s" % (k, v) for k, v in values.items()]
        return list(values)

    if seed is not None:
        # the CLI's words for what --seed refuses (a bool is not a seed, though Python counts it a whole number)
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**64:
            raise ValueError("seed: not a seed (a whole number from 0 to 18446744073709551615): %r" % (seed,))
    if seed_amplitude is not None:
        seed_amplitude = float(seed_amplitude)
    return Simulation(_secular.simulate(study, eps, assignments(set), assignments(initial), t_end, rtol, atol,
                                        samples, method, seed_amplitude, seed))


class Curve:
    """Points of a response as columns: parameter and amplitude (numpy arrays when numpy is
    installed, else lists), with the JSON's other columns of a sweep (time, settled) and, for a
    branch of the continuation, `stable` (True, False, or None: neither)."""

    def __init__(self, points, stable=None, columns=("parameter", "amplitude")):
        self.stable = stable
        self.columns = list(columns)
        for column in self.columns:
            setattr(self, column, _series([p[column] for p in points]))

    def __len__(self):
        return len(self.parameter)

    def __iter__(self):  # (parameter, amplitude) pairs
        return iter(zip(self.parameter, self.amplitude))

    def __repr__(self):
        stable = "" if self.stable is None else (" stable" if self.stable else " unstable")
        return "<secular.Curve%s: %d points>" % (stable, len(self))


class FoldCurve:
    """A fold curve of `secular response --curve Q:LO:HI` in the plane of two parameters: its
    points as columns (each parameter by name, amplitude: numpy arrays when numpy is installed),
    kind (per point: fold, branch point or cusp), cusp (a dict of the JSON's, or None) and inside
    (the fixed points counted between the folds that meet at the cusp, or None)."""

    def __init__(self, entry, names):
        points = entry["points"]
        self.columns = list(names) + ["amplitude"]
        for column in self.columns:
            setattr(self, column, _series([p[column] for p in points]))
        self.kind = [p["kind"] for p in points]
        self.cusp = entry.get("cusp")
        self.inside = entry.get("inside")

    def __len__(self):
        return len(self.kind)

    def __repr__(self):
        return "<secular.FoldCurve: %d points%s>" % (len(self), ", a cusp" if self.cusp else "")


class Response:
    """`secular response` as objects: everything its JSON has (`json`), the curves as numpy
    arrays, and from analyze's frequency response in the same parameter the backbone and the
    peak at the response's values.

    branches (Curve: parameter, amplitude, stable), folds (Curve), full ({"up", "down"}: Curve
    with time and settled, with full=True), jumps, backbone (Curve sampled over the branches'
    amplitudes; None where analyze has none) and backbone_expression (parameter = it, in the
    amplitude a), peak ((parameter, amplitude) or None), relation (the frequency-response
    relation = 0, as text), parameter, coordinate, eps, parameters (the other values), notes;
    bifurcations (the stability changes that are not folds: dicts of parameter, amplitude, kind)
    and, with curve=(Q, lo, hi), curve (its name and range) and fold_curves (FoldCurve)."""

    def __init__(self, data):
        self.json = _json.loads(data["json"])
        j = self.json
        self.parameter, self.coordinate, self.eps = j["parameter"], j["coordinate"], j["eps"]
        self.range = tuple(j["range"])
        self.parameters = dict(j["parameters"])
        self.branches = [Curve(b["points"], b["stable"]) for b in j["branches"]]
        self.folds = Curve(j["folds"])
        self.full = None
        if "full" in j:
            columns = ("parameter", "amplitude", "time", "settled")
            self.full = {direction: Curve(j["full"][direction], columns=columns) for direction in ("up", "down")}
        self.jumps = j.get("jumps")
        self.bifurcations = list(j.get("bifurcations", []))
        self.curve = j.get("curve")
        self.fold_curves = []
        if self.curve is not None:
            names = (self.parameter, self.curve["parameter"])
            self.fold_curves = [FoldCurve(entry, names) for entry in j.get("fold_curves", [])]
        self.notes = list(j.get("notes", []))
        analysis = data.get("analysis", {})
        self.relation = analysis.get("relation")
        self.backbone_expression = analysis.get("backbone")
        self.backbone = None
        if "backbone_parameter" in analysis:
            self.backbone = Curve([{"parameter": p, "amplitude": a} for p, a in
                                   zip(analysis["backbone_parameter"], analysis["backbone_amplitude"])])
        self.peak = tuple(analysis["peak"]) if "peak" in analysis else None
        self.analysis_note = analysis.get("note")

    def __repr__(self):
        return "<secular.Response %s in %s [%g, %g]: %d branches, %d folds>" % (
            self.coordinate, self.parameter, self.range[0], self.range[1], len(self.branches), len(self.folds))


def response(study, parameter, lo, hi, set=None, eps=None, coordinate=None, full=False, points=40, samples=9, curve=None):
    """The response by continuation of the slow flow's fixed points over `parameter` in [lo, hi]
    (as `secular response SPEC --parameter P --range LO:HI`); `set` a dict of the other
    parameters' values (default: the spec's certify section), full=True also sweeps the full
    equations up and down; curve=(Q, lo, hi) also continues the folds in the plane (parameter, Q)
    over [lo, hi] (`--curve Q:LO:HI`). A Response."""
    values = {str(k): float(v) for k, v in (set or {}).items()}
    curve_name, curve_lo, curve_hi = "", 0.0, 1.0
    if curve is not None:
        try:
            curve_name, curve_lo, curve_hi = str(curve[0]), float(curve[1]), float(curve[2])
        except (TypeError, ValueError, IndexError):
            raise ValueError("curve: a (name, lo, hi) triple, got %r" % (curve,)) from None
    return Response(_secular.response(study, str(parameter), float(lo), float(hi), values, eps, coordinate or "",
                                      bool(full), int(points), int(samples), curve_name, curve_lo, curve_hi))


class Comparison:
    """`secular compare SPEC --handwritten FILE.cpp --format json`: agree (every function given
    agrees with the generated one), functions (one dict per function, as the JSON: name, agree,
    max_rel_diff, where it is worst, ...), json (all of it)."""

    def __init__(self, json_text):
        self.json = _json.loads(json_text)
        self.agree = bool(self.json["agree"])
        self.functions = list(self.json["functions"])

    def __getitem__(self, name):
        for f in self.functions:
            if f["name"] == name:
                return f
        raise KeyError(name)

    def __bool__(self):
        return self.agree

    def __repr__(self):
        return "<secular.Comparison %s: %s>" % ("agree" if self.agree else "differ",
                                               ", ".join("%s %s" % (f["name"], "agrees" if f["agree"] else "differs")
                                                         for f in self.functions))


def compare(study, handwritten, set=None, eps=None):
    """The user's own C++ file (secular_full_rhs and/or secular_slow_rhs, design.md's
    signatures) against the generated code, as `secular compare SPEC --handwritten FILE.cpp`:
    `set` a dict or list of P=V, `eps` held (default: over certify's eps). A Comparison; a file
    that does not compile or defines neither function raises ValueError with the CLI's message."""
    if set is None:
        assignments = []
    elif isinstance(set, dict):
        assignments = ["%s=%s" % (k, v) for k, v in set.items()]
    else:
        assignments = list(set)
    return Comparison(_secular.compare(study, str(handwritten), assignments, None if eps is None else float(eps)))
