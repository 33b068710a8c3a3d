#!/usr/bin/env python3
"""Every #include "..." of gyrosphere's sources stays within the layers of docs/dev/architecture.md.

A header is included by its path from the top of the tree ("core/physics/model.h") or, within
its own folder, by its bare name ("model.h"). The include fails the check when
- it goes up with "..", or names a file that is neither in the including file's folder nor at
  that path from the top (generated .moc files excepted);
- the folder it reaches is not one that the including file's folder may include, by the table
  "| folder | may include |" of docs/dev/architecture.md.

usage: include_check.py SOURCE_DIR     checks the tree, prints every forbidden include
       include_check.py --self-test    checks that a forbidden include in a small tree fails
"""
import os
import re
import sys
import tempfile

SOURCE_FOLDERS = ("core", "app", "ui", "python", "tests", "bench", "resources")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
ROW = re.compile(r"^\|\s*`([a-z/]+)`\s*\|(.*)\|\s*$")


def layer_table(source_dir):
    """folder -> set of folders it may include (None: every folder), from the architecture doc."""
    doc = os.path.join(source_dir, "docs", "dev", "architecture.md")
    with open(doc, encoding="utf-8") as f:
        lines = f.read().splitlines()
    try:
        start = next(i for i, l in enumerate(lines) if re.match(r"^\|\s*folder\s*\|\s*may include\s*\|", l))
    except StopIteration:
        sys.exit(f"include_check: {doc} has no table '| folder | may include |'")
    table = {}
    for line in lines[start + 2:]:
        m = ROW.match(line)
        if not m:
            break
        cell = m.group(2).strip()
        table[m.group(1)] = None if cell == "every folder" else set(re.findall(r"`([a-z/]+)`", cell))
    return table


def folder_of(path, table):
    """The table's folder that holds path (the longest that is a prefix), or None."""
    best = None
    for folder in table:
        if (path + "/").startswith(folder + "/") and (best is None or len(folder) > len(best)):
            best = folder
    return best


def check(source_dir):
    """Every forbidden include as 'file:line: message'."""
    table = layer_table(source_dir)
    problems = []
    for top in SOURCE_FOLDERS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(source_dir, top)):
            dirnames[:] = sorted(d for d in dirnames if d != "corpus")
            for name in sorted(filenames):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.relpath(os.path.join(dirpath, name), source_dir)
                here = os.path.dirname(path)
                own = folder_of(path, table)
                with open(os.path.join(source_dir, path), encoding="utf-8") as f:
                    text = f.read()
                for m in INCLUDE.finditer(text):
                    target = m.group(1)
                    line = text.count("\n", 0, m.start()) + 1
                    where = f"{path}:{line}: #include \"{target}\""
                    if own is None:
                        problems.append(f"{where}: {here}/ is in no row of docs/dev/architecture.md's layer table")
                        continue
                    if ".." in target.split("/"):
                        problems.append(f"{where}: goes up with '..'; include a header by its path from the top "
                                        f"of the tree (e.g. \"core/physics/model.h\") or, in its own folder, by its name")
                        continue
                    if target.endswith(".moc"):
                        continue
                    if "/" not in target and os.path.isfile(os.path.join(source_dir, here, target)):
                        continue  # its own folder
                    if not os.path.isfile(os.path.join(source_dir, target)):
                        problems.append(f"{where}: no such file in {here}/ nor at that path from the top of the tree")
                        continue
                    theirs = folder_of(target, table)
                    allowed = table[own]
                    if theirs == own or allowed is None:
                        continue
                    if theirs not in allowed:
                        may = ", ".join(sorted(allowed)) if allowed else "no other folder"
                        problems.append(f"{where}: {own}/ may not include {theirs or os.path.dirname(target)}/ "
                                        f"(it may include: {may}; see docs/dev/architecture.md)")
    return problems


def self_test():
    """A small tree with one allowed and three forbidden includes: the check finds the three."""
    doc = ("| folder | may include |\n|---|---|\n| `low` | |\n| `high` | `low` |\n| `tests` | every folder |\n")
    files = {
        "docs/dev/architecture.md": doc,
        "low/a.h": "#pragma once\n",
        "low/b.cpp": '#include "a.h"\n#include "high/c.h"\n',    # up a layer
        "high/c.h": '#include "low/a.h"\n',                       # allowed
        "high/d.cpp": '#include "../low/a.h"\n#include "e.h"\n',  # '..'; no such file
        "tests/t.cpp": '#include "high/c.h"\n#include "t.moc"\n',   # allowed
    }
    global SOURCE_FOLDERS
    with tempfile.TemporaryDirectory() as root:
        for rel, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        saved, SOURCE_FOLDERS = SOURCE_FOLDERS, ("low", "high", "tests")
        try:
            problems = check(root)
        finally:
            SOURCE_FOLDERS = saved
    expected = ["low/b.cpp:2:", "high/d.cpp:1:", "high/d.cpp:2:"]
    found = [p.split(" ")[0] for p in problems]
    for p in problems:
        print("     found: " + p)
    if found != expected:
        print(f"FAIL the check found {found}, expected {expected}")
        return 1
    print("ok   the check refuses an include up a layer, one with '..' and one of no file, and allows the rest")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    problems = check(sys.argv[1])
    for p in problems:
        print("FAIL " + p)
    if problems:
        print(f"FAIL {len(problems)} include(s) outside the layers")
        return 1
    print("ok   every include of the sources stays within its layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
