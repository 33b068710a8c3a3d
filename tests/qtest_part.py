#!/usr/bin/env python3
"""Runs part K of N of a QtTest executable's test functions, so that CTest can run one long test
as several on the cores it has.

    qtest_part.py EXE K N [--leave F1,F2,...]

The functions are those `EXE -functions` lists, less the ones left out (--leave), dealt round in
their order: part K (1..N) takes the K-th, the (K+N)-th, ... Every listed function is in exactly
one part, so the N parts together run what EXE runs alone, less what is left out; a name given to
--leave that EXE does not have is an error (a renamed function must not silently run again).
The exit code is EXE's.
"""
import argparse
import subprocess
import sys


def functions(exe):
    listed = subprocess.run([exe, "-functions"], check=True, capture_output=True, text=True).stdout
    return [line.strip().removesuffix("()") for line in listed.splitlines() if line.strip().endswith("()")]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("exe")
    parser.add_argument("part", type=int)
    parser.add_argument("parts", type=int)
    parser.add_argument("--leave", default="")
    args = parser.parse_args()
    if not 1 <= args.part <= args.parts:
        sys.exit(f"qtest_part.py: part {args.part} of {args.parts}: a part is 1 to {args.parts}")
    names = functions(args.exe)
    leave = [name for name in args.leave.split(",") if name]
    unknown = [name for name in leave if name not in names]
    if unknown:
        sys.exit(f"qtest_part.py: {args.exe} has no test function {', '.join(unknown)} (left out by --leave)")
    kept = [name for name in names if name not in leave]
    mine = kept[args.part - 1::args.parts]
    if not mine:
        sys.exit(f"qtest_part.py: part {args.part} of {args.parts} of {args.exe} has no test function")
    print(f"part {args.part} of {args.parts}: {' '.join(mine)}", flush=True)
    sys.exit(subprocess.run([args.exe, *mine]).returncode)


if __name__ == "__main__":
    main()
