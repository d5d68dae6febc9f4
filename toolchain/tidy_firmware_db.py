#!/usr/bin/env python3
"""Rewrites a firmware build's compile_commands.json (arm-none-eabi-g++) for clang-tidy: adds
--target=arm-none-eabi and, per entry, the -isystem directories arm-none-eabi-g++ itself uses
for that entry's core flags (its libstdc++ multilib headers, which clang does not find alone).
Usage: tidy_firmware_db.py IN.json OUT.json"""
import json
import re
import shlex
import subprocess
import sys

CORE = re.compile(r"^-m(cpu|fpu|float-abi|thumb|arch)")
cache = {}


def gcc_includes(compiler, core_flags):
    key = (compiler, tuple(core_flags))
    if key not in cache:
        out = subprocess.run([compiler, *core_flags, "-xc++", "-E", "-v", "-"], input="",
                             capture_output=True, text=True, check=True).stderr
        block = out.split("#include <...> search starts here:")[1].split("End of search list.")[0]
        cache[key] = [d.strip() for d in block.splitlines() if d.strip()]
    return cache[key]


def main():
    entries = json.load(open(sys.argv[1]))
    for e in entries:
        args = shlex.split(e["command"])
        core = [a for a in args[1:] if CORE.match(a)]
        extra = ["--target=arm-none-eabi"]
        for d in gcc_includes(args[0], core):
            extra += ["-isystem", d]
        e["command"] = shlex.join([args[0], *extra, *args[1:]])
    json.dump(entries, open(sys.argv[2], "w"), indent=1)


if __name__ == "__main__":
    main()
