#!/usr/bin/env bash
# Installs, with apt-get and only when missing, every Debian package this project needs.
# Idempotent; prints nothing when everything is already there. Run as root on Debian bookworm.
set -euo pipefail

packages=(
    # host build and tests
    cmake ninja-build g++ make pkg-config
    googletest libgtest-dev libgmock-dev libbenchmark-dev
    zlib1g-dev          # imu-sim reads gzip'd recordings (tests/data) directly
    libeigen3-dev       # independent oracle for the rotation maths (host tests only)
    nlohmann-json3-dev  # imu-sim's JSON output (eval --json): valid JSON for any file name
    # cross toolchain and emulator
    gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi
    qemu-system-arm
    # Linux on Arm boards (Raspberry Pi), build only: cross compilers and the target's zlib from
    # Debian's multiarch archive (nlohmann-json3-dev above is header-only and serves all)
    g++-aarch64-linux-gnu g++-arm-linux-gnueabihf zlib1g-dev:arm64 zlib1g-dev:armhf
    # analysis (clang for fuzzing and sanitizers, clang-tidy, cppcheck, clang-format)
    clang clang-tidy clang-format cppcheck libclang-rt-14-dev
    # cross-checks: the independent accuracy scorer needs numpy; sigrok decodes I2C captures
    python3 python3-numpy
    # the viewer page's browser tests (tests/browser): Debian's chromium driven from node
    chromium nodejs
)
# npm comes with Debian's nodejs as the package npm, or inside a nodejs that bundles it.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null | grep -q '^ii'; then
        missing+=("$p")
    fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
    echo "setup: must run as root to install packages (or install them yourself)" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
# A package of another architecture (zlib1g-dev:arm64) needs that architecture enabled first.
for p in "${missing[@]}"; do
    case "$p" in
    *:*)
        arch="${p##*:}"
        if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
            dpkg --add-architecture "$arch"
        fi
        ;;
    esac
done
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
