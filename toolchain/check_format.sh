#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted as .clang-format says (LLVM base, 4 spaces,
# 100 columns). Fix with: clang-format -i $(git ls-files '*.cpp' '*.hpp')
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
if ! clang-format --dry-run --Werror "${files[@]}" 2>/tmp/clang-format.log; then
    grep -E '(warning|error):' /tmp/clang-format.log | head -20 >&2
    echo "format: $(grep -cE '(warning|error):' /tmp/clang-format.log) places differ from .clang-format" >&2
    exit 1
fi
echo "format: ${#files[@]} files match .clang-format"
