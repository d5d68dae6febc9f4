#!/usr/bin/env bash
# The README's test command: installs what is missing, then configures, builds and tests every
# preset (host unit tests, sanitizers, release build with benchmarks, both real-board images and
# the emulated images under QEMU, 30 s of every fuzz harness, the Arm Linux cross builds). Stops at
# the first failing preset.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/setup.sh

# Firmware first: the host tests compare the host replay with the QEMU replay images.
presets=(stm32f411-blackpill stm32f103-bluepill
         qemu-netduinoplus2 qemu-stm32vldiscovery qemu-stm32vldiscovery-armv6m
         host host-sanitize host-release host-fuzz
         linux-aarch64 linux-armhf)
if [ $# -gt 0 ]; then
    presets=("$@")
else
    bash toolchain/check_format.sh
    bash toolchain/check_tidy.sh
    bash toolchain/check_cppcheck.sh
fi
for preset in "${presets[@]}"; do
    echo "==== ${preset}"
    cmake --workflow --preset "${preset}"
done
if [ $# -eq 0 ]; then
    bash toolchain/check_stack.sh # worst-case stack of every firmware image vs __stack_size
fi
echo "==== all presets passed: ${presets[*]}"
