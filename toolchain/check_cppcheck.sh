#!/usr/bin/env bash
# cppcheck (2.10) over the project's own code: hal/ drivers/ fusion/ firmware/ host_sim/ (every
# .cpp, and the headers through them, in every preprocessor configuration, so the firmware
# boards are checked too). Warnings, performance and portability; suppressions only in place,
# `// cppcheck-suppress id ; reason`. Fails on any finding. tests/ is not checked (GoogleTest's
# macros are unknown to cppcheck without its full headers).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build/cppcheck
start=$(date +%s)
# Temporary --suppress=id:file options while another change to a file is in progress (empty:
# every suppression is in place, next to its reason).
pending=()
status=0
cppcheck -q -j2 -I. --std=c++17 --language=c++ --enable=warning,performance,portability \
    --inline-suppr --error-exitcode=1 --cppcheck-build-dir=build/cppcheck \
    --template='{file}:{line}:{column}: {severity}: {message} [{id}]' \
    "${pending[@]}" hal drivers fusion firmware host_sim 2>build/cppcheck/findings.log || status=$?
seconds=$(( $(date +%s) - start ))
if [ "${status}" -ne 0 ] || [ -s build/cppcheck/findings.log ]; then
    cat build/cppcheck/findings.log >&2
    echo "cppcheck: $(grep -c ': ' build/cppcheck/findings.log) findings (${seconds} s)" >&2
    exit 1
fi
echo "cppcheck: hal drivers fusion firmware host_sim clean (${seconds} s)"
