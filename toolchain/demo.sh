#!/usr/bin/env bash
# The README's main command (the demo). Installs what is missing, builds imu-sim and the
# emulated Cortex-M4F replay image, then replays a bundled real recording (BROAD trial 02, first
# 70 s, optical ground truth) through the whole stack: driver over the replayed I2C traffic,
# robust Madgwick filter, binary UART protocol, decoder. Once on the host and once in the
# emulated STM32F405 under QEMU; prints the accuracy against the truth, checks that the two
# agree bit for bit, and writes the plot to out/demo/plot.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/setup.sh

input=tests/data/e2e/broad_02_first70s.csv.gz
out=out/demo
mkdir -p "$out"
jobs=$(nproc 2>/dev/null || echo 2)

echo "==== building imu-sim (host-release) and the qemu-netduinoplus2 replay image"
cmake --preset host-release >/dev/null
cmake --build --preset host-release --target imu-sim -j "$jobs" >/dev/null
cmake --preset qemu-netduinoplus2 >/dev/null
cmake --build --preset qemu-netduinoplus2 --target replay-fw -j "$jobs" | grep -E "FLASH|RAM" || true
sim=build/host-release/host_sim/imu-sim

echo "==== host: $input through driver, robust filter, protocol and decoder"
"$sim" replay "$input" --filter robust -o "$out/host.csv" --uart-out "$out/host.bin"
"$sim" eval --truth "$input" "$out/host.csv"

echo "==== emulated STM32F405 (QEMU netduinoplus2): the real firmware image on the same input"
"$sim" qemu --board netduinoplus2 "$input" --filter robust -o "$out/qemu.csv" \
    --uart-out "$out/qemu.bin"
"$sim" eval --truth "$input" "$out/qemu.csv"
if cmp -s "$out/host.bin" "$out/qemu.bin"; then
    echo "host and emulated MCU: UART output identical ($(stat -c %s "$out/qemu.bin") bytes)"
else
    echo "host and emulated MCU DIFFER: see $out/host.bin and $out/qemu.bin" >&2
    exit 1
fi

"$sim" plot --truth "$input" "$out/host.csv" -o "$out/plot.svg" \
    --title "BROAD trial 02 (first 70 s), robust filter against optical truth"
echo "==== done: plot in $out/plot.svg"
