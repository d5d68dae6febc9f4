#!/usr/bin/env bash
# End to end: calibrate one simulated sensor on a six-position capture, then replay the smooth
# walkthrough (seeds 1-10, the same sensor: --sensor-seed) without and with that calibration,
# and against the ideal sensor's runs of the same motion; prints the inclination RMSE of each and
# their means. Fails unless the calibration brings the mean within MAX_GAP degrees of the ideal
# runs'. METHOD is calibrate's --method (six, fit or board: what the board itself computes).
# Usage: calibrate_e2e.sh IMU_SIM WORKDIR MAX_GAP [METHOD]
set -euo pipefail
sim=$1
dir=$2
max_gap=$3
method=${4:-six}
mkdir -p "$dir"
cd "$dir"
rmse() { "$sim" eval --truth "$1" "$2" | sed -n 's/^incl_rmse_deg=//p'; }
"$sim" gen --scenario six-position --duration 95 --seed 1 --sensor-seed 42 -o six.csv 2>/dev/null
"$sim" calibrate six.csv --method "$method" -o cal.json >/dev/null
sum_raw=0 sum_cal=0 sum_ideal=0
for seed in 1 2 3 4 5 6 7 8 9 10; do
    "$sim" gen --scenario smooth --seed "$seed" --sensor-seed 42 -o "s$seed.csv" \
        --truth "t$seed.csv" 2>/dev/null
    "$sim" gen --scenario smooth --seed "$seed" --ideal -o "i$seed.csv" --truth "ti$seed.csv" \
        2>/dev/null
    "$sim" replay "s$seed.csv" -o "raw$seed.csv" 2>/dev/null
    "$sim" replay "s$seed.csv" --calibration cal.json -o "cal$seed.csv" 2>/dev/null
    "$sim" replay "i$seed.csv" -o "ideal$seed.csv" 2>/dev/null
    raw=$(rmse "t$seed.csv" "raw$seed.csv")
    cal=$(rmse "t$seed.csv" "cal$seed.csv")
    ideal=$(rmse "ti$seed.csv" "ideal$seed.csv")
    echo "seed $seed: inclination RMSE raw $raw, calibrated $cal, ideal sensor $ideal deg"
    sum_raw=$(awk "BEGIN { print $sum_raw + $raw }")
    sum_cal=$(awk "BEGIN { print $sum_cal + $cal }")
    sum_ideal=$(awk "BEGIN { print $sum_ideal + $ideal }")
done
awk -v r="$sum_raw" -v c="$sum_cal" -v i="$sum_ideal" -v max="$max_gap" 'BEGIN {
    printf "mean: raw %.3f, calibrated %.3f, ideal %.3f deg; calibrated - ideal %.3f deg (limit %s)\n",
           r / 10, c / 10, i / 10, (c - i) / 10, max
    exit ((c - i) / 10 <= max && c < r) ? 0 : 1
}'
