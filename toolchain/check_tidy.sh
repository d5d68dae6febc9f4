#!/usr/bin/env bash
# clang-tidy (Debian clang-tidy 14, checks in .clang-tidy) over the project's own .cpp files and
# the headers they include from hal/ drivers/ fusion/ firmware/ host_sim/ (HeaderFilterRegex):
# the host sources with the compile_commands.json of a host configure in build/tidy, and the
# firmware sources (boards, startup, app mains, hal/stm32*, hal/cortex_m) with the databases of
# the firmware presets configured in build/tidy-fw/<preset>, rewritten for clang's Arm target
# (toolchain/tidy_firmware_db.py). Fails on any finding.
# tests/ is not checked: GoogleTest's macros trip bugprone-*/readability-* on every TEST() and
# would triple the run time; the tests are held to -Werror and run under ASan + UBSan instead.
# Usage: bash toolchain/check_tidy.sh [file.cpp...]   (files: host database only)
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/tidy
mkdir -p build/tidy-fw # the configure logs sit next to the build folders
tidy=$(command -v clang-tidy-14 || command -v clang-tidy)

# Files whose findings are listed but not fatal, e.g. while another change to them is in
# progress (empty: every file is held to zero findings).
pending=()

cmake -S . -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    >"${build}.configure.log" 2>&1 || { cat "${build}.configure.log" >&2; exit 1; }
if [ $# -gt 0 ]; then
    files=("$@")
else
    mapfile -t files < <(python3 -c '
import json, sys
root = sys.argv[1] + "/"
for f in sorted({e["file"] for e in json.load(open(sys.argv[2]))}):
    rel = f[len(root):] if f.startswith(root) else f
    if rel.split("/")[0] in ("hal", "drivers", "fusion", "firmware", "host_sim"):
        print(rel)' "$PWD" "${build}/compile_commands.json")
fi
start=$(date +%s)
log=${build}/clang-tidy.log
printf '%s\n' "${files[@]}" | xargs -P2 -n2 "${tidy}" -p "${build}" --quiet >"${log}" 2>&1 || true
if [ $# -eq 0 ]; then
    # One preset per board (the ARMv6-M preset differs from qemu-stm32vldiscovery by -mcpu only).
    for preset in stm32f411-blackpill stm32f103-bluepill qemu-netduinoplus2 qemu-stm32vldiscovery; do
        dir=build/tidy-fw/${preset}
        cmake --preset "${preset}" -B "${dir}" >"${dir}.configure.log" 2>&1 ||
            { cat "${dir}.configure.log" >&2; exit 1; }
        mkdir -p "${dir}/tidy"
        python3 toolchain/tidy_firmware_db.py "${dir}/compile_commands.json" \
            "${dir}/tidy/compile_commands.json"
        mapfile -t fw < <(python3 -c '
import json, sys
for e in json.load(open(sys.argv[1])):
    print(e["file"])' "${dir}/tidy/compile_commands.json")
        files+=("${fw[@]}")
        printf '%s\n' "${fw[@]}" |
            xargs -P2 -n2 "${tidy}" -p "${dir}/tidy" --quiet >>"${log}" 2>&1 || true
    done
fi
# One line per finding, each file:line:col once (a header is seen from many .cpp files).
mapfile -t findings < <(grep -E '^[^ ]+:[0-9]+:[0-9]+: (warning|error): ' "${log}" |
                        sed "s|^${PWD}/||" | sort -u)
fatal=()
for f in "${findings[@]}"; do
    skip=0
    for p in "${pending[@]}"; do
        [[ "${f}" == "${p}:"* ]] && skip=1
    done
    if [ "${skip}" = 1 ]; then
        echo "clang-tidy (pending, not counted): ${f}"
    else
        fatal+=("${f}")
    fi
done
seconds=$(( $(date +%s) - start ))
if [ "${#fatal[@]}" -gt 0 ]; then
    printf '%s\n' "${fatal[@]}" >&2
    echo "clang-tidy: ${#fatal[@]} findings in ${#files[@]} files (${seconds} s); full output: ${log}" >&2
    exit 1
fi
echo "clang-tidy: ${#files[@]} files clean (${seconds} s)"
