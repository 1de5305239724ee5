#!/usr/bin/env python3
"""The grid commands on 1 and 2 workers: threads and `mpirun -n 2` (docs/scaling.md quotes it).

    bench/grid_scaling.py SECULAR [--rounds N] [--only NAME]

Each map runs `rounds` times on one thread, on two threads and under mpirun -n 2 (one thread a
rank), in an order that alternates, so that a change in the machine's load falls on every kind
alike. Printed per map and kind: the median and the spread (min to max) of the process's wall
time and of the grid's own time where its JSON has one (`wall_s` of floquet: the chart alone,
without start-up, derivation and MPI's start), the speed-up over one thread, and the cost per
point. The load average before and after is printed too: on a shared machine the numbers mean
what the load lets them mean.
"""
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

MAPS = {
    # name: (arguments, points, output file whose wall_s is the grid's)
    "floquet_dimer_200": (["floquet", "derivations/dimer_sliding.yaml", "--x", "eta:-1:1", "--y", "eps:0.01:0.5", "--grid", "200",
                           "--no-render", "-o", "{out}"], 200 * 200, "floquet_dimer_sliding.json"),
    "certify_duffing_8eps": (["certify", "derivations/parametric_duffing.yaml", "--eps", "0.01,0.008,0.006,0.005,0.004,0.003,0.0025,0.002",
                              "--json", "{out}/certify.json"], 8, None),
    # One point a value of k: the continuation in sigma and the two sweeps of 40 values there.
    "response_duffing_40x16": (["response", "tests/specs/textbook/forced_duffing_hysteresis.yaml", "--parameter", "sigma", "--range", "-1:3",
                                "--eps", "0.05", "--full", "--points", "40", "--over", "k:0.02:0.8:16", "--no-render", "-o", "{out}"], 16,
                               "response_forced_duffing_hysteresis_over_k.json"),
}


def command(secular, args, out, kind):
    cmd = [secular] + [a.replace("{out}", out) for a in args] + ["--threads", "2" if kind == "threads" else "1"]
    if kind == "mpi":
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", "2"] + cmd
    return cmd


def once(secular, args, grid_file, kind):
    with tempfile.TemporaryDirectory(prefix="grid_scaling_") as out:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.monotonic()
        r = subprocess.run(command(secular, args, out, kind), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        wall = time.monotonic() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        # The CPU time of the run and all its processes (mpirun's ranks among them): against the
        # serial run's, what the workers cost beyond the work, whatever the machine's load.
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        if r.returncode != 0:
            raise SystemExit(f"{kind}: exit {r.returncode}: {r.stderr}")
        grid = None
        if grid_file:
            with open(os.path.join(out, grid_file)) as f:
                grid = json.load(f)["wall_s"]
        return wall, grid, cpu


def summary(values):
    return statistics.median(values), min(values), max(values)


def main(argv):
    secular = argv[1] if len(argv) > 1 and not argv[1].startswith("--") else "build/secular"
    rounds = 5
    only = None
    for a in argv[1:]:
        if a.startswith("--rounds="):
            rounds = int(a.split("=", 1)[1])
        if a.startswith("--only="):
            only = a.split("=", 1)[1]
    kinds = ["serial", "threads"] + (["mpi"] if shutil.which("mpirun") else [])
    print(f"load average before: {os.getloadavg()}, {os.cpu_count()} cores, {rounds} rounds")
    for name, (args, points, grid_file) in MAPS.items():
        if only and only not in name:
            continue
        once(secular, args, grid_file, "serial")  # the compiled code into the cache first
        walls = {k: [] for k in kinds}
        grids = {k: [] for k in kinds}
        cpus = {k: [] for k in kinds}
        for r in range(rounds):
            for k in kinds if r % 2 == 0 else reversed(kinds):
                wall, grid, cpu = once(secular, args, grid_file, k)
                walls[k].append(wall)
                cpus[k].append(cpu)
                if grid is not None:
                    grids[k].append(grid)
        print(f"\n{name}: {points} points")
        base_wall = summary(walls["serial"])[0]
        base_grid = summary(grids["serial"])[0] if grids["serial"] else None
        for k in kinds:
            m, lo, hi = summary(walls[k])
            line = f"  {k:8s} process {m:7.3f} s ({lo:.3f}-{hi:.3f}), speed-up {base_wall / m:5.2f}"
            if grids[k]:
                gm, glo, ghi = summary(grids[k])
                line += f"; grid {gm:7.3f} s ({glo:.3f}-{ghi:.3f}), speed-up {base_grid / gm:5.2f}"
                # The speed-up of each round against the median of one thread: its spread.
                line += f" [{min(base_grid / x for x in grids[k]):.2f}-{max(base_grid / x for x in grids[k]):.2f}]"
                # Best against best: on a shared machine the least disturbed round of each.
                line += f", best {min(grids['serial']) / glo:.2f}"
            per_point = (summary(grids[k])[0] if grids[k] else m) / points
            line += f", {per_point * 1e3:.3f} ms a point (x workers: {per_point * 1e3 * (1 if k == 'serial' else 2):.3f})"
            cpu = summary(cpus[k])[0]
            line += f"; CPU {cpu:.3f} s ({cpu / summary(cpus['serial'])[0]:.2f} of serial's)"
            print(line)
    print(f"\nload average after: {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
