#!/usr/bin/python3
"""`import secular` (build/python, PYTHONPATH) against the CLI, on the forced Duffing oscillator.

    test_module.py SECULAR

Run from the source root with PYTHONPATH naming build/python. The amplitude equation must be
the JSON's (and N&M's 2 I (A' + mu A) + 3 alpha |A|^2 A - k/2 exp(I sigma T1) = 0), the
simulation's length and final state those of `secular simulate`.
"""

import json
import os
import subprocess
import sys
import unittest

import sympy
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

import secular

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import json_keys  # noqa: E402

SPEC = "tests/specs/textbook/forced_duffing.yaml"
SECULAR = None  # the executable, from the command line


def cli(*args):
    done = subprocess.run([SECULAR, *args], capture_output=True, text=True, check=True)
    return done.stdout


class ForcedDuffing(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.study = secular.load(SPEC)

    def test_load(self):
        self.assertEqual(self.study.name, "forced_duffing")
        self.assertEqual(self.study.parameters, ["mu", "alpha", "k", "sigma"])
        with self.assertRaises(ValueError) as bad:
            secular.load("tests/specs/bad/unknown_symbol.yaml")
        self.assertIn("unknown_symbol.yaml", str(bad.exception))
        # The derivation time limit travels with the study (no process-wide setting).
        long = secular.load("tests/specs/bad/limits/duffing_order25.yaml", max_order_seconds=0.1)
        with self.assertRaises(ValueError) as limit:
            secular.derive(long)
        self.assertIn("--max-order-seconds", str(limit.exception))
        with self.assertRaises(ValueError):
            secular.load(SPEC, max_order_seconds=-1)

    def test_derive(self):
        d = secular.derive(self.study)
        self.assertIsInstance(d, secular.Derivation)
        eq = d.amplitude_equations[0]
        self.assertIsInstance(eq, sympy.Eq)
        A, T1 = d.symbols["A"], d.symbols["T1"]
        self.assertEqual(eq.lhs, sympy.Derivative(A, T1))
        mu, alpha, k, sigma = (d.symbols[n] for n in ("mu", "alpha", "k", "sigma"))
        self.assertTrue(mu.is_real and T1.is_real and A.is_real is None)
        # the JSON's rhs, parsed as a script would
        entry = d.json["amplitude_equations"][0]
        self.assertEqual((entry["amplitude"], entry["timescale"]), ("A", "T1"))
        from_json = parse_expr(entry["rhs"], local_dict=dict(d.symbols),
                               transformations=standard_transformations + (convert_xor,))
        self.assertEqual(sympy.expand(eq.rhs - from_json), 0)
        # and the CLI's (GiNaC orders terms by hash, so the strings may differ: compare values)
        from_cli = parse_expr(json.loads(cli("derive", SPEC, "--format", "json"))["amplitude_equations"][0]["rhs"],
                              local_dict=dict(d.symbols), transformations=standard_transformations + (convert_xor,))
        self.assertEqual(sympy.expand(eq.rhs - from_cli), 0)
        # Nayfeh & Mook: 2 I (A' + mu A) + 3 alpha |A|^2 A - k/2 exp(I sigma T1) = 0
        expected = (-3 * alpha * A**2 * sympy.conjugate(A) + k / 2 * sympy.exp(sympy.I * sigma * T1)) / (2 * sympy.I) - mu * A
        self.assertEqual(sympy.simplify(sympy.expand(eq.rhs - expected)), 0)
        self.assertEqual(sorted(d.corrections), sorted(d.json["corrections"]))
        self.assertIn("u0", d.leading)

    def test_analyze(self):
        a = secular.analyze(self.study)
        self.assertEqual(len(a.frequency_response), len(a.json["frequency_response"]))
        self.assertGreater(len(a.frequency_response), 0)
        relation = a.frequency_response[0]["relation"]
        from_json = parse_expr(a.json["frequency_response"][0]["relation"], local_dict=dict(a.symbols),
                               transformations=standard_transformations + (convert_xor,))
        self.assertEqual(sympy.expand(relation - from_json), 0)
        self.assertEqual(len(a.polar), 2)
        # what the JSON has beside the expressions: N&M's peak k/(2 mu) on the backbone 3/8 alpha a^2
        fr = a.frequency_response[0]
        mu, alpha, k, amp = (a.symbols[n] for n in ("mu", "alpha", "k", "a"))
        self.assertEqual(sympy.simplify(fr["peak"]["amplitude"] - k / (2 * mu)), 0)
        self.assertEqual(sympy.simplify(fr["backbone"] - sympy.Rational(3, 8) * alpha * amp**2), 0)
        self.assertEqual(fr["folds"], [])
        point = a.fixed_points[0]
        self.assertIs(point["stable"], True)
        self.assertEqual(point["type"], "stable node")
        self.assertEqual(len(point["eigenvalues"]), 2)
        self.assertTrue(all(complex(e).real < 0 for e in point["eigenvalues"]))

    def test_every_json_key(self):
        """The objects carry every key of `secular analyze --format json`, equal (json_keys.py),
        here and on a limit cycle (van der Pol), a tongue (parametric Duffing) and the dimer's
        reduced phases and invariants."""
        for spec in (SPEC, "tests/specs/textbook/van_der_pol.yaml", "derivations/parametric_duffing.yaml",
                     "derivations/dimer_well.yaml"):
            a = secular.analyze(secular.load(spec))
            cli_json = json.loads(cli("analyze", spec, "--format", "json"))
            self.assertEqual(a.json, cli_json, spec)
            json_keys.analysis(lambda name: getattr(a, name), cli_json, a.symbols, spec)
        cycle = secular.analyze(secular.load("tests/specs/textbook/van_der_pol.yaml")).limit_cycles[0]
        self.assertEqual((cycle["amplitude"]["u"], cycle["stable"], cycle["exponent"], cycle["orders"]), (2, True, -1, 1))

    def test_response(self):
        r = secular.response(self.study, "sigma", -1, 3)
        cli_json = json.loads(cli("response", SPEC, "--parameter", "sigma", "--range=-1:3", "--format", "json"))
        self.assertEqual(r.json, cli_json)
        self.assertEqual(len(r.branches), len(cli_json["branches"]))
        for branch, entry in zip(r.branches, cli_json["branches"]):
            self.assertIs(branch.stable, entry["stable"])
            self.assertEqual(list(branch.parameter), [p["parameter"] for p in entry["points"]])
            self.assertEqual(list(branch.amplitude), [p["amplitude"] for p in entry["points"]])
        self.assertEqual(len(r.folds), len(cli_json["folds"]))
        # analyze's peak at mu = 0.5, k = 1, alpha = 1: amplitude k/(2 mu) = 1 at sigma = 3/32 alpha k^2/mu^2
        self.assertEqual(r.peak, (0.375, 1.0))
        top = max(max(b.amplitude) for b in r.branches)
        self.assertAlmostEqual(top, 1.0, delta=2e-3)  # the continuation's points straddle the peak
        self.assertAlmostEqual(float(max(r.backbone.amplitude)), 1.1 * top, places=12)
        for p, amp in r.backbone:  # sigma = 3/8 alpha a^2
            self.assertAlmostEqual(p, 0.375 * amp**2, places=12)
        # a hardening response with folds (mu = 0.05)
        folded = secular.response(self.study, "sigma", -1, 3, set={"mu": 0.05})
        cli_folded = json.loads(cli("response", SPEC, "--parameter", "sigma", "--range=-1:3", "--set", "mu=0.05",
                                    "--format", "json"))
        self.assertEqual(folded.json, cli_folded)
        self.assertEqual(len(folded.folds), len(cli_folded["folds"]))
        self.assertGreaterEqual(len(folded.folds), 1)  # the lower fold (the upper is past sigma = 3)
        self.assertEqual(list(folded.folds.parameter), [f["parameter"] for f in cli_folded["folds"]])
        self.assertEqual({b.stable for b in folded.branches}, {True, False})
        try:
            import numpy
            self.assertIsInstance(r.branches[0].amplitude, numpy.ndarray)
            self.assertIsInstance(r.folds.parameter, numpy.ndarray)
        except ImportError:
            self.assertIsInstance(r.branches[0].amplitude, list)
        with self.assertRaises(ValueError) as bad:
            secular.response(self.study, "beta", 0, 1)
        self.assertIn("unknown parameter", str(bad.exception))

    def test_response_fold_curves(self):
        # --curve k:0:1 as objects: the JSON is the CLI's, the fold curve's columns are named by
        # the two parameters, its cusp at sigma = sqrt(3) mu, k = (256 sqrt(3) mu^3/27)^(1/2).
        values = {"mu": 0.1, "k": 0.5, "alpha": 1}
        r = secular.response(self.study, "sigma", -1, 3, set=values, curve=("k", 0, 1))
        cli_json = json.loads(cli("response", SPEC, "--parameter", "sigma", "--range=-1:3", "--set", "mu=0.1", "--set", "k=0.5",
                                  "--set", "alpha=1", "--curve", "k:0:1", "--format", "json"))
        self.assertEqual(r.json, cli_json)
        self.assertEqual(r.curve["parameter"], "k")
        self.assertEqual(len(r.fold_curves), len(cli_json["fold_curves"]))
        self.assertGreaterEqual(len(r.fold_curves), 1)
        curve = r.fold_curves[0]
        self.assertEqual(curve.columns, ["sigma", "k", "amplitude"])
        self.assertEqual(list(curve.k), [p["k"] for p in cli_json["fold_curves"][0]["points"]])
        self.assertEqual(curve.kind, [p["kind"] for p in cli_json["fold_curves"][0]["points"]])
        self.assertAlmostEqual(curve.cusp["sigma"], 3 ** 0.5 * 0.1, places=7)
        self.assertAlmostEqual(curve.cusp["k"], (256 * 3 ** 0.5 * 0.1 ** 3 / 27) ** 0.5, places=7)
        self.assertEqual(curve.inside["fixed_points"], 3)
        self.assertEqual(r.bifurcations, cli_json["bifurcations"])
        self.assertEqual(secular.response(self.study, "sigma", -1, 3).fold_curves, [])
        with self.assertRaises(ValueError) as same:
            secular.response(self.study, "sigma", -1, 3, curve=("sigma", 0, 1))
        self.assertIn("it is the parameter of the range", str(same.exception))
        with self.assertRaises(ValueError):
            secular.response(self.study, "sigma", -1, 3, curve="k")

    def test_compare_handwritten(self):
        right = secular.compare(self.study, handwritten="tests/specs/handwritten/forced_duffing.cpp")
        self.assertTrue(right.agree)
        self.assertEqual([f["name"] for f in right.functions], ["secular_full_rhs", "secular_slow_rhs"])
        self.assertTrue(all(f["max_rel_diff"] < 1e-12 for f in right.functions))
        wrong = secular.compare(self.study, handwritten="tests/specs/handwritten/wrong_sign.cpp")
        self.assertFalse(wrong.agree)
        full = wrong["secular_full_rhs"]
        self.assertFalse(full["agree"])
        self.assertGreater(full["max_rel_diff"], 0.01)
        self.assertIn("state", full["where"])  # where the difference is worst
        cli_wrong = json.loads(cli("compare", SPEC, "--handwritten", "tests/specs/handwritten/wrong_sign.cpp",
                                   "--format", "json"))
        self.assertEqual(set(wrong.json), set(cli_wrong))
        self.assertEqual(wrong.json["agree"], cli_wrong["agree"])
        self.assertEqual(full["max_rel_diff"], cli_wrong["functions"][0]["max_rel_diff"])  # the same seeded points
        self.assertEqual(full["where"], cli_wrong["functions"][0]["where"])
        with self.assertRaises(ValueError) as bad:
            secular.compare(self.study, handwritten="tests/specs/handwritten/no_function.cpp")
        self.assertIn("no_function.cpp", str(bad.exception))

    def test_simulate(self):
        run = secular.simulate(self.study, eps=0.1, samples=200)
        cli_run = json.loads(cli("simulate", SPEC, "--eps", "0.1", "--format", "json"))
        csv = cli("simulate", SPEC, "--eps", "0.1", "--format", "csv").strip().splitlines()
        self.assertEqual(run.names, list(cli_run["final"]))  # u, diff(u,t)
        self.assertEqual(len(run), 200)
        self.assertEqual(len(run["u"]), 200)
        self.assertAlmostEqual(float(run.t[-1]), cli_run["t_end"], places=12)
        for name, value in cli_run["final"].items():
            self.assertAlmostEqual(run.final[name], value, delta=1e-8 * (1 + abs(value)), msg=name)
        # the default sampling is the CLI's
        default = secular.simulate(self.study, eps=0.1)
        self.assertEqual(len(default), len(csv) - 1)
        self.assertEqual(default.stats["method"], cli_run["method"])
        try:
            import numpy
            self.assertIsInstance(run.t, numpy.ndarray)
        except ImportError:
            self.assertIsInstance(run.t, list)

    def test_simulate_seed(self):
        """seed_amplitude and seed are the CLI's --seed-amplitude and --seed: the same
        perturbation added to the initial state, the same run; a seed without an amplitude and a
        seed that is not a whole number from 0 to 2^64 - 1 are bad input."""
        cli_run = json.loads(cli("simulate", SPEC, "--eps", "0.1", "--seed-amplitude", "1e-3", "--seed", "7",
                                 "--format", "json"))
        run = secular.simulate(self.study, eps=0.1, seed_amplitude=1e-3, seed=7)
        self.assertEqual({name: float(run[name][0]) for name in run.names}, cli_run["initial"])
        self.assertEqual(cli_run["initial"], cli_run["seed"]["perturbation"])  # forced_duffing starts at rest
        for name, value in cli_run["final"].items():
            self.assertAlmostEqual(run.final[name], value, delta=1e-8 * (1 + abs(value)), msg=name)
        other = secular.simulate(self.study, eps=0.1, seed_amplitude=1e-3, seed=8)
        self.assertNotEqual(float(other["u"][0]), float(run["u"][0]))
        default = secular.simulate(self.study, eps=0.1, seed_amplitude=1e-3)  # seed 1, as the CLI
        cli_default = json.loads(cli("simulate", SPEC, "--eps", "0.1", "--seed-amplitude", "1e-3", "--format", "json"))
        self.assertEqual(float(default["u"][0]), cli_default["initial"]["u"])
        for bad_seed in (-1, 2**64, 1.5, "7", True):
            with self.assertRaises(ValueError, msg=repr(bad_seed)) as bad:
                secular.simulate(self.study, eps=0.1, seed_amplitude=1e-3, seed=bad_seed)
            self.assertIn("not a seed", str(bad.exception))
        with self.assertRaises(ValueError) as alone:
            secular.simulate(self.study, eps=0.1, seed=7)
        self.assertIn("give its size with --seed-amplitude", str(alone.exception))
        with self.assertRaises(ValueError) as negative:
            secular.simulate(self.study, eps=0.1, seed_amplitude=-1e-3)
        self.assertIn("finite number >= 0", str(negative.exception))


class BadArguments(unittest.TestCase):
    """eps of certify follows the CLI's rules (the same check, check_certify_eps), an unknown
    method of simulate is bad input: ValueError naming the argument, never an internal error."""

    @classmethod
    def setUpClass(cls):
        cls.study = secular.load(SPEC)

    def test_certify_eps(self):
        for eps in ([2, 3], [-1, 0.1], [0, 0.1], [float("inf"), 0.1], [float("nan"), 0.1], [0.6, 0.3], [0.1], 0.1):
            with self.assertRaises(ValueError, msg=str(eps)) as bad:
                secular.certify(self.study, eps=eps)
            self.assertTrue(str(bad.exception).startswith("eps: "), str(bad.exception))
            self.assertNotIn("internal error", str(bad.exception))
        with self.assertRaises(ValueError) as twice:
            secular.certify(self.study, eps=[0.1, 0.1])
        self.assertIn("given twice", str(twice.exception))

    def test_simulate_method(self):
        with self.assertRaises(ValueError) as bad:
            secular.simulate(self.study, eps=0.1, method="bogus")
        self.assertIn("method", str(bad.exception))
        self.assertIn("bogus", str(bad.exception))
        self.assertNotIn("internal error", str(bad.exception))


class InProcess(unittest.TestCase):
    """secular.derive is the CLI's derive: the same JSON on the specs bench/oscilate_inprocess.py
    times (so that the bench measures the work `secular derive` does), the same text and LaTeX
    (made when first read), and expressions equal to sympify's of the engine's SymPy text (the
    package evaluates that text directly, without parse_expr's tokenizer, where it holds no float)."""

    BENCH_SPECS = ("bench/specs/free_duffing.yaml", "bench/specs/duffing_third_order.yaml",
                   "tests/specs/textbook/duffing_fifth_order.yaml", "bench/specs/duffing_seventh_order.yaml",
                   "bench/specs/mathieu_duffing_third_order.yaml")

    @staticmethod
    def timeless(x):  # without the per-order "seconds"
        if isinstance(x, dict):
            return {k: InProcess.timeless(v) for k, v in x.items() if k != "seconds"}
        if isinstance(x, list):
            return [InProcess.timeless(v) for v in x]
        return x

    def test_bench_specs_json(self):
        for spec in self.BENCH_SPECS:
            d = secular.derive(secular.load(spec))
            cli_json = json.loads(cli("derive", spec, "--format", "json"))
            self.assertEqual(self.timeless(d.json), self.timeless(cli_json), spec)
            self.assertEqual(len(d.amplitude_equations), len(cli_json["amplitude_equations"]), spec)

    def test_text_and_latex(self):
        spec = "bench/specs/mathieu_duffing_third_order.yaml"
        d = secular.derive(secular.load(spec))
        self.assertNotIn("corrections", vars(d))  # converted when first read
        self.assertEqual(sorted(d.corrections), sorted(d.json["corrections"]))
        self.assertEqual(d.text, cli("derive", spec))
        self.assertEqual(d.latex, cli("derive", spec, "--format", "latex"))
        self.assertIs(d.text, d.text)  # made once

    def test_expressions_as_sympify(self):
        from secular import _secular
        # floats (forced_duffing_second_order's analysis), radicals, exponentials of the forcing
        for spec in (SPEC, "tests/specs/textbook/forced_duffing_second_order.yaml",
                     "bench/specs/mathieu_duffing_third_order.yaml", "tests/specs/textbook/duffing_sqrt_km.yaml"):
            study = secular.load(spec)
            for kind, raw in (("derive", _secular.derive(study)), ("analyze", _secular.analyze(study))):
                names = secular._namespace(raw["document"]["symbols"])
                texts = []

                def collect(value):
                    if isinstance(value, tuple):
                        texts.append(value[1])
                    elif isinstance(value, (list, dict)):
                        for v in (value.values() if isinstance(value, dict) else value):
                            collect(v)

                for section in raw["document"]["sections"]:
                    for e in section["entries"]:
                        texts.extend(e[k] for k in ("value", "variable", "time", "upper") if e[k])
                        collect(e["data"])
                        collect([v for _, v in e["fields"]])
                self.assertGreater(len(texts), 0, spec)
                for text in texts:
                    self.assertEqual(sympy.srepr(secular._sympify(text, names)),
                                     sympy.srepr(sympy.sympify(text, locals=names)), "%s %s: %s" % (spec, kind, text))


if __name__ == "__main__":
    SECULAR = sys.argv.pop(1)
    unittest.main()
