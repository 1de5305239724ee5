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
#   bench/run.sh grid [--rounds=N] [--only=NAME]  # the grid commands on 1 thread, 2 threads and
#                                            # mpirun -n 2 (bench/grid_scaling.py, docs/scaling.md)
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
if [[ ${1:-} == grid ]]; then
    shift
    if ! cmake --build "$build" -j"$jobs" --target secular; then
        echo "bench/run.sh: cannot build secular" >&2
        exit 3
    fi
    echo "== the grid commands' workers: bench/grid_scaling.py $build/secular $*"
    exec python3 bench/grid_scaling.py "$build/secular" "$@"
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
echo "== reference (published figures for another tool, not measured here)"
echo "  OSCILATE (SymPy): ~45 s for the parametric Duffing to third order,"
echo "                    ~11 s for the free Duffing to fifth order, on this kind of machine."
