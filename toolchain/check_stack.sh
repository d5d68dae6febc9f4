#!/usr/bin/env bash
# Worst-case stack of every firmware image, from gcc's -fstack-usage / -fcallgraph-info=su,
# checked against the board linker script's __stack_size (toolchain/stack_usage.py has the
# model: main loop from Reset_Handler, plus one configurable-priority handler, HardFault and NMI,
# each with its exception frame). Builds each firmware preset with those flags in
# build/tidy-stack/<preset> (the preset's own build is not touched). Fails when an image does not
# fit, or has recursion, an unresolved indirect call or an unbounded dynamic frame.
# Usage: bash toolchain/check_stack.sh [preset...]   (default: every firmware preset)
set -euo pipefail
cd "$(dirname "$0")/.."
presets=(stm32f411-blackpill stm32f103-bluepill
         qemu-netduinoplus2 qemu-stm32vldiscovery qemu-stm32vldiscovery-armv6m)
[ $# -gt 0 ] && presets=("$@")
start=$(date +%s)
mkdir -p build/tidy-stack # the build logs sit next to the build folders
status=0
for preset in "${presets[@]}"; do
    dir=build/tidy-stack/${preset}
    # Relink every image, so the link-time call graphs (*.ltrans*.ci) are this build's.
    rm -f "${dir}"/firmware/boards/*.elf "${dir}"/firmware/boards/*.ltrans*
    if ! { CXXFLAGS="-fstack-usage -fcallgraph-info=su" cmake --preset "${preset}" -B "${dir}" &&
           cmake --build "${dir}" -j2; } >"${dir}.log" 2>&1; then
        tail -20 "${dir}.log" >&2
        echo "stack: ${preset}: build failed (${dir}.log)" >&2
        exit 1
    fi
    board=$(sed -n 's/^FIRMWARE_BOARD:STRING=//p' "${dir}/CMakeCache.txt")
    ld=$(ls firmware/boards/"${board}"/*.ld)
    fpu=()
    grep -q '^CMAKE_TOOLCHAIN_FILE:.*cortex-m4f' "${dir}/CMakeCache.txt" && fpu=(--fpu)
    echo "== ${preset} (${board}, $(basename "${ld}"))"
    for elf in "${dir}"/firmware/boards/*.elf; do
        python3 toolchain/stack_usage.py --build-dir "${dir}" --elf "${elf}" --ld "${ld}" \
            "${fpu[@]}" || status=1
    done
done
echo "stack: $([ ${status} = 0 ] && echo "every image fits" || echo FAILED) ($(( $(date +%s) - start )) s)"
exit "${status}"
