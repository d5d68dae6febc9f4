#!/usr/bin/env bash
# Every bench_maths operation against Eigen: per operation, six rounds of the Fusion_/Eigen_ pair
# run alternately (random interleaving, 3 repetitions of 0.1 s), then the minimum per_op of
# each side and their ratio as a Markdown table. The minimum over alternating runs is what is
# stable on a shared machine (docs/performance.md).
# Usage: bash tests/bench/compare_maths.sh build/host-release/tests/bench/bench_maths
set -euo pipefail
bin=${1:?usage: compare_maths.sh PATH/TO/bench_maths}
ops=(multiply_float multiply_double rotate_float rotate_double to_matrix_float to_matrix_double
     from_matrix_float from_matrix_double from_euler_float from_euler_double to_euler_float
     to_euler_double slerp_float slerp_double slerp_near_float slerp_near_double)
for op in "${ops[@]}"; do
    for _ in 1 2 3 4 5 6; do
        "${bin}" --benchmark_filter="^(Fusion|Eigen)_${op}\$" --benchmark_repetitions=3 \
            --benchmark_min_time=0.1 --benchmark_enable_random_interleaving=true \
            --benchmark_format=csv 2>/dev/null
    done
done | python3 -c '
import collections, csv, sys
ops = sys.argv[1:]
best = collections.defaultdict(lambda: float("inf"))
for row in csv.reader(sys.stdin):
    if row and row[0].startswith(("Fusion_", "Eigen_")) and "_" in row[0] and not row[0].endswith(
            ("_mean", "_median", "_stddev", "_cv")):
        best[row[0]] = min(best[row[0]], float(row[-1]) * 1e9)
print("| operation | fusion ns | Eigen ns | ratio |")
print("|---|---:|---:|---:|")
for op in ops:
    f, e = best["Fusion_" + op], best["Eigen_" + op]
    name, scalar = op.rsplit("_", 1)
    label = name.replace("_", " ")
    print(f"| {label}, {scalar} | {f:.2f} | {e:.2f} | {f / e:.2f} |")
' "${ops[@]}"
