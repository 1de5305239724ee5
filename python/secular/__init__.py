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

Expressions are SymPy objects: the engine prints them with its SymPy print context (the
text of `secular derive --format sympy`) and they are sympified here with the symbols
declared as the engine declares them (parameters and times real, amplitudes complex).
"""

import json as _json

import sympy as _sympy

from . import _secular
from ._secular import Study

try:
    import numpy as _numpy
except ImportError:  # time series stay lists
    _numpy = None

__all__ = ["Study", "load", "derive", "analyze", "certify", "simulate", "Derivation", "Analysis", "Simulation"]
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


def _sympify(text, names):
    return _sympy.sympify(text, locals=names) if text else None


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
        return {"parameter": _sympify(entry["variable"], names), "about": entry["key"], "lower": value,
                "upper": _sympify(entry["upper"], names)}
    return {key: _sympify(text, names) for key, text in entry["fields"]}


class _Document:
    """Sections as attributes: lists, or dicts by name where the JSON has a map."""

    def __init__(self, data, json_text, text):
        self.symbols = _namespace(data["symbols"])
        self.title = data["title"]
        self.sections = []
        for section in data["sections"]:
            entries = [(e["key"], _entry(e, self.symbols)) for e in section["entries"]]
            setattr(self, section["name"], dict(entries) if section["keyed"] else [v for _, v in entries])
            self.sections.append(section["name"])
        self.json = _json.loads(json_text)
        self.text = text

    def __repr__(self):
        return "<secular.%s %s: %s>" % (type(self).__name__, self.title, ", ".join(self.sections))


class Derivation(_Document):
    """amplitude_equations (list of Eq(Derivative(A, Tk), rhs)), rotor_rates, corrections and
    leading (dicts of Eq by name), json (what `secular derive --format json` prints), text, latex."""

    def __init__(self, data):
        super().__init__(data["document"], data["json"], data["text"])
        self.latex = data["latex"]


class Analysis(_Document):
    """flow, real_states, autonomous, polar, reduced (lists of Eq), invariants (dict),
    fixed_points and limit_cycles (lists of dicts), frequency_response (Eq(relation, 0)),
    tongues (dicts parameter, about, lower, upper), json, text."""

    def __init__(self, data):
        super().__init__(data["document"], data["json"], data["text"])


def derive(study):
    """The amplitude equations and corrections of a loaded spec, as a Derivation."""
    return Derivation(_secular.derive(study))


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


def simulate(study, eps=None, set=None, initial=None, t_end=None, rtol=1e-10, atol=1e-12, samples=0, method="auto"):
    """Integrate the full equations (as `secular simulate`): `set` a dict or list of P=V,
    `initial` a dict or list of Q=V (initial conditions default to the spec's certify section)."""

    def assignments(values):
        if values is None:
            return []
        if isinstance(values, dict):
            return ["%s=%s" % (k, v) for k, v in values.items()]
        return list(values)

    return Simulation(_secular.simulate(study, eps, assignments(set), assignments(initial), t_end, rtol, atol,
                                        samples, method))
