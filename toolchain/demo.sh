#!/usr/bin/env bash
# The README's main command (the demo). Installs what is missing, builds the emulated
# Cortex-M4F image and boots it under QEMU: the firmware prints its banner (board, core, clock)
# and its boot self-test, and QEMU exits with the firmware's own exit code.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/setup.sh

echo "==== building the qemu-netduinoplus2 image"
cmake --preset qemu-netduinoplus2 >/dev/null
cmake --build --preset qemu-netduinoplus2 --target imu-fw | grep -E "FLASH|RAM" || true

echo "==== booting it under QEMU (STM32F405, Cortex-M4F)"
qemu-system-arm -M netduinoplus2 -nographic -monitor none \
    -semihosting-config enable=on,target=native \
    -kernel build/qemu-netduinoplus2/firmware/boards/imu-fw.elf </dev/null
echo "==== firmware exited with status $?"
