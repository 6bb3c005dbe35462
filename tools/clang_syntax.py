#!/usr/bin/env python3
"""Compiles the sources that the clang fuzz build leaves out (tests/, benchmarks/ and the MPI
module core/mpi/, when the GCC build has it) with
clang++ -fsyntax-only and the project's warnings as errors, from the commands of a GCC build's
compile_commands.json, two at a time. Exit status 1 if any file fails.

    tools/clang_syntax.py [BUILD_DIR]      (default build)
"""
import concurrent.futures
import json
import pathlib
import shlex
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def check(entry):
    args = shlex.split(entry["command"])
    out = ["clang++"]
    skip = False
    for a in args[1:]:
        if skip:
            skip = False
        elif a == "-o":
            skip = True
        elif a != "-c":
            out.append(a)
    out += ["-fsyntax-only", "-Werror"]
    r = subprocess.run(out, cwd=entry["directory"], capture_output=True, text=True)
    return entry["file"], r.returncode, r.stderr


def main():
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build")
    entries = [e for e in json.loads((build / "compile_commands.json").read_text())
               if pathlib.Path(e["file"]).resolve().is_relative_to(ROOT / "tests")
               or pathlib.Path(e["file"]).resolve().is_relative_to(ROOT / "benchmarks")
               or pathlib.Path(e["file"]).resolve().is_relative_to(ROOT / "core" / "mpi")]
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        for file, rc, err in pool.map(check, entries):
            if rc:
                failed += 1
                print(f"clang_syntax: {file} fails:\n{err}")
    print(f"clang_syntax: {len(entries) - failed} of {len(entries)} files compile with clang++ "
          f"-Werror")
    return 1 if failed or not entries else 0


if __name__ == "__main__":
    sys.exit(main())
