#!/usr/bin/env python3
"""A grid command's output is the same whatever its workers (design.md, "Commands").

    grid_workers.py SECULAR "floquet SPEC ... -o {out}"
        runs the command on one thread, on two threads and under
        `mpirun --allow-run-as-root --oversubscribe -n 2` (one thread a rank), each with an
        output folder of its own ({out}), and compares every file they wrote byte for byte;
        JSON files with the keys that hold times or say who computed (wall_s, cpu_s, workers)
        taken out, and with `workers` checked to say serial 1, threads 2 and mpi 2.
    grid_workers.py SECULAR --fail "certify SPEC"
        the command has a point that fails: every run exits 3 and, under mpirun, the message
        names the grid point and the rank that computed it.

    grid_workers.py SECULAR --interrupt "floquet SPEC ... -o {out}"
        a long grid stopped by SIGINT while it computes (to the process; under mpirun to mpirun,
        which passes SIGTERM on to the ranks): no JSON written, a non-zero exit, no rank left.

    grid_workers.py SECULAR --spec-mismatch SPEC
        under mpirun rank 1 reads another text than rank 0 (SPEC with a comment added): the run
        stops with that said, exit 3, before any point.

Exit status 77 (CTest's skip) after the serial and threaded checks when mpirun is missing.
"""
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

TIMING_KEYS = {"wall_s", "cpu_s", "workers"}
SKIP = 77


def mpirun():
    return shutil.which("mpirun")


def command(secular, template, out, workers):
    args = [a.replace("{out}", out) for a in shlex.split(template)]
    threads = ["--threads", "2" if workers == "threads" else "1"]
    cmd = [secular] + args + threads
    if workers == "mpi":
        cmd = [mpirun(), "--allow-run-as-root", "--oversubscribe", "-n", "2"] + cmd
    return cmd


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)


def without_timing(value):
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items() if k not in TIMING_KEYS}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


def workers_said(value, found):
    """Every `workers` entry of a JSON document."""
    if isinstance(value, dict):
        for k, v in value.items():
            if k == "workers":
                found.append(v)
            else:
                workers_said(v, found)
    elif isinstance(value, list):
        for v in value:
            workers_said(v, found)
    return found


def files_of(folder):
    out = {}
    for root, _, names in os.walk(folder):
        for n in names:
            path = os.path.join(root, n)
            out[os.path.relpath(path, folder)] = path
    return out


def comparable(path, workers, problems):
    with open(path, "rb") as f:
        data = f.read()
    if not path.endswith(".json"):
        return data
    doc = json.loads(data)
    expected = {"serial": {"kind": "serial", "count": 1}, "threads": {"kind": "threads", "count": 2}, "mpi": {"kind": "mpi", "count": 2}}[workers]
    said = workers_said(doc, [])
    if not said:
        problems.append(f"{path}: no `workers` key")
    for w in said:
        if w != expected:
            problems.append(f"{path}: workers {w}, expected {expected}")
    return json.dumps(without_timing(doc), indent=1, sort_keys=True).encode()


def compare(secular, template):
    kinds = ["serial", "threads"] + (["mpi"] if mpirun() else [])
    problems = []
    outputs = {}
    said = {}
    with tempfile.TemporaryDirectory(prefix="grid_workers_") as scratch:
        for workers in kinds:
            out = os.path.join(scratch, workers)
            os.makedirs(out)
            cmd = command(secular, template, out, workers)
            r = run(cmd)
            if r.returncode != 0:
                print(f"FAIL: {' '.join(cmd)} exited {r.returncode}\n{r.stdout}\n{r.stderr}")
                return 1
            said[workers] = [line for line in r.stderr.splitlines() if line.startswith("secular")]
            if workers == "mpi" and len(said["mpi"]) != len(said["serial"]):
                problems.append(f"under mpirun {len(said['mpi'])} lines of ours on stderr, serially {len(said['serial'])}: only rank 0 prints")
            outputs[workers] = {name: comparable(path, workers, problems) for name, path in files_of(out).items()}
        reference = outputs["serial"]
        if not reference:
            problems.append("the command wrote no file")
        for workers in kinds[1:]:
            mine = outputs[workers]
            if sorted(mine) != sorted(reference):
                problems.append(f"{workers}: files {sorted(mine)} against serial {sorted(reference)}")
                continue
            for name in sorted(reference):
                if mine[name] != reference[name]:
                    problems.append(f"{workers}: {name} differs from the serial run's")
    for p in problems:
        print("FAIL: " + p)
    if problems:
        return 1
    print(f"same output from {', '.join(kinds)}: {sorted(outputs['serial'])}")
    if not mpirun():
        print("SKIPPED the mpirun run: no mpirun on PATH (apt-get install openmpi-bin libopenmpi-dev)")
        return SKIP
    return 0


def failing(secular, template):
    problems = []
    for workers in ["serial", "threads"] + (["mpi"] if mpirun() else []):
        with tempfile.TemporaryDirectory(prefix="grid_workers_") as out:
            cmd = command(secular, template, out, workers)
            r = run(cmd)
            if r.returncode != 3:
                problems.append(f"{workers}: exit status {r.returncode}, expected 3\n{r.stderr}")
            if workers == "mpi":
                m = re.search(r"grid point (\d+) \(rank ([01]) of 2\): (.*)", r.stderr)
                if not m:
                    problems.append(f"mpi: no 'grid point N (rank R of 2): why' in\n{r.stderr}")
                else:
                    print(f"mpi: grid point {m.group(1)} on rank {m.group(2)}: {m.group(3)[:100]}")
                if r.stderr.count("grid point") != 1:
                    problems.append(f"mpi: the failure is reported {r.stderr.count('grid point')} times (only rank 0 prints)")
    for p in problems:
        print("FAIL: " + p)
    if problems:
        return 1
    if not mpirun():
        print("SKIPPED the mpirun run: no mpirun on PATH")
        return SKIP
    return 0


def interrupted(secular, template):
    import signal
    import time
    problems = []
    for workers in ["threads"] + (["mpi"] if mpirun() else []):
        with tempfile.TemporaryDirectory(prefix="grid_workers_") as scratch:
            out = os.path.join(scratch, "out")
            cmd = command(secular, template, out, workers)
            p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            # Stopped once the grid has started: its line says so ("the chart, ...", "the hysteresis map, ...").
            start = time.monotonic()
            seen = ""
            while "the chart" not in seen and "the hysteresis map" not in seen and time.monotonic() - start < 120:
                line = p.stderr.readline()
                if not line:
                    break
                seen += line
            time.sleep(0.5)
            p.send_signal(signal.SIGINT)
            try:
                _, err = p.communicate(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                problems.append(f"{workers}: still running 10 s after SIGINT (the grid took no notice)")
                continue
            written = [n for n in files_of(scratch) if n.endswith(".json")]
            if written:
                problems.append(f"{workers}: interrupted, yet wrote {written}")
            if p.returncode == 0:
                problems.append(f"{workers}: exit status 0 after SIGINT")
            print(f"{workers}: exit {p.returncode} after SIGINT, files {sorted(files_of(scratch))}")
            left = subprocess.run(["pgrep", "-f", out], stdout=subprocess.PIPE, text=True).stdout.split()
            if left:
                problems.append(f"{workers}: processes left after SIGINT: {left}")
    for p_ in problems:
        print("FAIL: " + p_)
    if problems:
        return 1
    if not mpirun():
        print("SKIPPED the mpirun run: no mpirun on PATH")
        return SKIP
    return 0


def spec_mismatch(secular, spec):
    if not mpirun():
        print("SKIPPED: no mpirun on PATH")
        return SKIP
    with tempfile.TemporaryDirectory(prefix="grid_workers_") as scratch:
        with open(spec) as f:
            text = f.read()
        for rank, extra in ((0, ""), (1, "# another text on rank 1\n")):
            with open(os.path.join(scratch, f"spec{rank}.yaml"), "w") as f:
                f.write(text + extra)
        script = f'exec "{secular}" certify "{scratch}/spec$OMPI_COMM_WORLD_RANK.yaml" --threads 1 --json "{scratch}/out.json"'
        r = run([mpirun(), "--allow-run-as-root", "--oversubscribe", "-n", "2", "sh", "-c", script])
        problems = []
        if r.returncode != 3:
            problems.append(f"exit status {r.returncode}, expected 3")
        if "rank 1 read another spec text than rank 0" not in r.stderr:
            problems.append(f"no 'rank 1 read another spec text than rank 0' in\n{r.stderr}")
        if os.path.exists(os.path.join(scratch, "out.json")):
            problems.append("the run wrote its JSON")
    for p_ in problems:
        print("FAIL: " + p_)
    return 1 if problems else 0


def main(argv):
    if len(argv) == 4 and argv[2] == "--spec-mismatch":
        return spec_mismatch(argv[1], argv[3])
    if len(argv) == 4 and argv[2] == "--fail":
        return failing(argv[1], argv[3])
    if len(argv) == 4 and argv[2] == "--interrupt":
        return interrupted(argv[1], argv[3])
    if len(argv) != 3:
        print(__doc__)
        return 2
    return compare(argv[1], argv[2])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
