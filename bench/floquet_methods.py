#!/usr/bin/env python3
"""floquet's monodromy, rk4 against taylor, on the charts the tests use (docs/taylor.md).

    floquet_methods.py SECULAR [--rounds=N] [--only=NAME]

Each chart is computed on one thread (--threads 1) by rk4 at 8192 steps a period (the
reference, once), rk4 at 256 and 512 and taylor at 1e-10 and 1e-12 (best of N rounds of the
chart's own wall_s, the spec's compilation and the process outside it); printed: the time per
cell and the largest difference of max |lambda| over the chart from the reference, and the
unstable cells (max |lambda| > 1 + 1e-8) of each. Run from the source tree (bench/run.sh floquet).
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

CHARTS = {
    "dimer_trivial": "derivations/dimer_sliding.yaml --x eta:-1:1 --y eps:0.01:0.5 --grid 40",
    "dimer_sliding": "derivations/dimer_sliding.yaml --x eta:-1:1 --y eps:0.01:0.5 --grid 20 --about diff(x,tau)=1",
    "parametric_duffing": "derivations/parametric_duffing.yaml --x delta1:-1.5:1.5 --y eps:0:0.3 --grid 41",
    "damped_mathieu": "tests/specs/textbook/damped_mathieu.yaml --x delta1:-1:1 --y F:0:1.2 --set mu=0.1 --eps 0.02 --grid 41",
    "duffing_superharmonic": "tests/specs/textbook/duffing_superharmonic.yaml --x sigma:-1:1 --y K:0:2 --set mu=0.2 --set alpha=1 --eps 0.05 --grid 7",
}
METHODS = ["rk4 --steps 256", "rk4 --steps 512", "taylor --tolerance 1e-10", "taylor --tolerance 1e-12"]
REFERENCE = "rk4 --steps 8192"


def chart(secular, args, method, scratch):
    out = os.path.join(scratch, method.replace(" ", "_"))
    cmd = [secular, "floquet", *args.split(), "--no-render", "--threads", "1", "--method", *method.split(), "-o", out]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(glob.glob(os.path.join(out, "floquet_*.json"))[0]) as f:
        return json.load(f)


def main(argv):
    secular = argv[1]
    rounds, only = 3, None
    for a in argv[2:]:
        if a.startswith("--rounds="):
            rounds = int(a.split("=", 1)[1])
        elif a.startswith("--only="):
            only = a.split("=", 1)[1]
    print(f"{'chart':22s} {'method':24s} {'us/cell':>8s} {'max |d|lambda||':>16s} {'unstable':>8s}  steps a period")
    for name, args in CHARTS.items():
        if only and name != only:
            continue
        with tempfile.TemporaryDirectory(prefix="floquet_methods_") as scratch:
            ref = chart(secular, args, REFERENCE, scratch)
            cells = len(ref["max_abs_multiplier"])
            for method in METHODS:
                best = None
                for _ in range(rounds):
                    j = chart(secular, args, method, scratch)
                    best = j if best is None or j["wall_s"] < best["wall_s"] else best
                diff = max(abs(a - b) for a, b in zip(best["max_abs_multiplier"], ref["max_abs_multiplier"]))
                unstable = sum(1 for a in best["max_abs_multiplier"] if a > 1 + 1e-8)
                steps = best.get("taylor_steps_per_period") or best.get("steps_per_period")
                if isinstance(steps, dict):
                    steps = f"{steps['min']}-{steps['max']}"
                print(f"{name:22s} {method:24s} {best['wall_s'] * 1e6 / cells:8.1f} {diff:16.1e} {unstable:8d}  {steps}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
