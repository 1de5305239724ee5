#!/usr/bin/env bash
# Engine timings: builds Release in $BUILD_DIR (default build/), runs bench/derive_orders (a
# per-order table) and bench/bench_derive (Google Benchmark), then times whole processes of
# `secular derive` on the paper's three specs (hyperfine if installed, else a bash loop).
#
#   bench/run.sh                       # from anywhere; RUNS=20 BUILD_DIR=build-bench bench/run.sh
#   bench/run.sh --benchmark_filter=dimer   # extra arguments go to bench_derive
#   bench/run.sh integrate [--rounds=N]      # only the integrators: bench/bench_integrate
#                                            # (docs/numerics.md; a few minutes, most of it in
#                                            # the slow methods' tolerance scans)
#   bench/run.sh anchor [--rounds=N] [--periods=N]  # taylor, dop853, CVODE, rkf78 on the dimer to
#                                            # 1e-8, in process and through simulate, and the
#                                            # free Duffing's energy drift (docs/taylor.md)
#   OSCILATE_SRC=DIR bench/run.sh inprocess [--repeats=N] [--budget=S]  # secular.derive against
#                                            # OSCILATE (a checkout in DIR) in one Python process:
#                                            # free Duffing to orders 1, 3, 5, 7, Mathieu-Duffing to
#                                            # 3 (bench/oscilate_inprocess.py; ~5 minutes, nearly
#                                            # all OSCILATE's; bench/oscilate_inprocess.txt).
#                                            # $PYTHON (default python3) runs it
#   bench/run.sh grid [--rounds=N] [--only=NAME]  # the grid commands on 1 thread, 2 threads and
#                                            # mpirun -n 2 (bench/grid_scaling.py, docs/scaling.md)
#   bench/run.sh floquet [--rounds=N] [--only=NAME]  # floquet's monodromy by rk4 and taylor on
#                                            # the tests' charts, against rk4 at 8192 steps
#                                            # (bench/floquet_methods.py, docs/taylor.md)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build=${BUILD_DIR:-build}
runs=${RUNS:-10}
jobs=${JOBS:-$(nproc)}
paper_specs=(derivations/parametric_duffing.yaml derivations/dimer_well.yaml derivations/dimer_sliding.yaml)

echo "== configure and build (Release) in $build"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
if [[ ${1:-} == anchor ]]; then
    shift
    if ! cmake --build "$build" -j"$jobs" --target bench_anchor secular; then
        echo "bench/run.sh: cannot build bench_anchor" >&2
        exit 3
    fi
    echo "== issue 26's anchor: $build/bench/bench_anchor --secular=$build/secular $*"
    exec "$build/bench/bench_anchor" --secular="$build/secular" "$@"
fi
if [[ ${1:-} == inprocess ]]; then
    shift
    if ! cmake --build "$build" -j"$jobs" --target secular_python; then
        echo "bench/run.sh: cannot build the Python module (secular_python: is pybind11-dev installed?)" >&2
        exit 3
    fi
    echo "== in process: ${PYTHON:-python3} bench/oscilate_inprocess.py --build=$build $*"
    exec "${PYTHON:-python3}" bench/oscilate_inprocess.py --build="$build" "$@"
fi
if [[ ${1:-} == grid ]]; then
    shift
    if ! cmake --build "$build" -j"$jobs" --target secular; then
        echo "bench/run.sh: cannot build secular" >&2
        exit 3
    fi
    echo "== the grid commands' workers: bench/grid_scaling.py $build/secular $*"
    exec python3 bench/grid_scaling.py "$build/secular" "$@"
fi
if [[ ${1:-} == floquet ]]; then
    shift
    if ! cmake --build "$build" -j"$jobs" --target secular; then
        echo "bench/run.sh: cannot build secular" >&2
        exit 3
    fi
    echo "== floquet's methods: bench/floquet_methods.py $build/secular $*"
    exec python3 bench/floquet_methods.py "$build/secular" "$@"
fi
if [[ ${1:-} == integrate ]]; then
    shift
    if ! cmake --build "$build" -j"$jobs" --target bench_integrate; then
        echo "bench/run.sh: cannot build bench_integrate (is libbenchmark-dev installed?)" >&2
        exit 3
    fi
    echo "== integrators on the dimer: $build/bench/bench_integrate --benchmark_filter=NONE $*"
    exec "$build/bench/bench_integrate" --benchmark_filter=NONE "$@"
fi
if ! cmake --build "$build" -j"$jobs" --target bench_derive derive_orders; then
    echo "bench/run.sh: cannot build the benchmarks (is libbenchmark-dev installed? find_package(benchmark) adds bench/)" >&2
    exit 3
fi

echo
echo "== per-order seconds: $build/bench/derive_orders"
"$build/bench/derive_orders" 7

echo "== Google Benchmark: $build/bench/bench_derive $*"
"$build/bench/bench_derive" "$@"

echo
echo "== whole processes: $build/secular derive SPEC ($runs runs each)"
if ! cmake --build "$build" -j"$jobs" --target secular >/dev/null 2>&1 || [[ ! -x $build/secular ]]; then
    echo "skipped: the secular CLI does not build (yet) in $build"
else
    if command -v hyperfine >/dev/null; then
        commands=()
        for spec in "${paper_specs[@]}"; do commands+=("$build/secular derive $spec"); done
        hyperfine --warmup 2 --runs "$runs" "${commands[@]}"
    else
        echo "(hyperfine not installed: bash loop with date +%s.%N; seconds per process)"
        printf '  %-38s %10s %10s %10s\n' spec mean min max
        for spec in "${paper_specs[@]}"; do
            "$build/secular" derive "$spec" >/dev/null  # warm the page cache
            times=()
            for ((i = 0; i < runs; ++i)); do
                start=$(date +%s.%N)
                "$build/secular" derive "$spec" >/dev/null
                end=$(date +%s.%N)
                times+=("$start $end")
            done
            printf '%s\n' "${times[@]}" | awk -v spec="$spec" '
                { t = $2 - $1; s += t; if (NR == 1 || t < lo) lo = t; if (t > hi) hi = t }
                END { printf "  %-38s %10.4f %10.4f %10.4f\n", spec, s / NR, lo, hi }'
        done
    fi
fi

echo
if [[ -n ${OSCILATE_SRC:-} ]] && command -v "${PYTHON:-python3}" >/dev/null && cmake --build "$build" -j"$jobs" --target secular_python >/dev/null 2>&1; then
    echo "== OSCILATE ($OSCILATE_SRC) measured here, in the same Python process as secular.derive"
    "${PYTHON:-python3}" bench/oscilate_inprocess.py --build="$build" --cases=free5,mathieu3 --repeats=3 || true
else
    echo "== OSCILATE, as bench/oscilate_inprocess.py measured it on the development machine (bench/oscilate_inprocess.txt;"
    echo "   OSCILATE_SRC=DIR, a checkout of VinceECN/OSCILATE, to measure it here): medians of three runs, load 5 to 7 on 2 cores"
    echo "  OSCILATE 1.0.6 (SymPy 1.14): free Duffing to order 5 12 to 15 s, to order 7 30 to 40 s; Mathieu-Duffing to"
    echo "  order 3 55 to 57 s; the ratio to secular.derive in the same process 280 to 770 on these three"
fi
