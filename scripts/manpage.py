#!/usr/bin/env python3
"""Writes gyrosphere's man page from what `gyrosphere --help` prints, so that the two never differ.

usage: manpage.py GYROSPHERE OUT.1 VERSION

The help text's first line is the description; blocks headed `usage:`, `options:`, `presets:` and
`exit codes:` become SYNOPSIS, OPTIONS, PRESETS and EXIT STATUS; any other block keeps its own
heading. FILES and EXAMPLES are written here.
"""
import datetime
import os
import re
import subprocess
import sys

FILES = [
    ("~/.local/share/gyrosphere/gyrosphere/parameter-sets/",
     "your own parameter sets: Save Parameter Set starts here, and the Presets menu lists them"),
    ("~/.config/gyrosphere/gyrosphere.conf",
     "the window's layout, the last folder and the last-used parameters"),
    ("PREFIX/share/gyrosphere/presets/",
     "the shipped presets as parameter-set files (JSON); a file added here is a preset too"),
]

EXAMPLES = [
    ("Start the window on Case 1:", "gyrosphere --preset case1"),
    ("Run Case 2 on a slippery floor without a window and write one CSV row per sample:",
     "gyrosphere --headless --preset case2 --set mu=0.02 --set mu_k=0.01 --csv case2.csv"),
    ("Replay a session saved from the window and draw its plots:",
     "gyrosphere --headless --session demo.session.json --figures figures"),
    ("Sweep the feedback gain over 7 values, two runs at a time:",
     "gyrosphere --headless --preset case2 --sweep K1=0.5:2.0:7 --jobs 2 --out-dir sweep"),
    ("Hand the same sweep to GNU parallel, one command line a run, then gather it and draw it:",
     "gyrosphere --headless --preset case2 --sweep K1=0.5:2.0:7 --out-dir sweep --emit-jobs jobs.txt; "
     "parallel --jobs 2 < jobs.txt; gyrosphere --headless --merge sweep --figures sweep/figures"),
    ("Print the parameter table:", "gyrosphere --list-params"),
]


def roff(text):
    """Escapes text for roff: backslashes, hyphens of options, and a leading dot or quote."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    if text[:1] in (".", "'"):
        text = "\\&" + text
    return text


def blocks(help_text):
    """The description line, then (heading, lines) for each block of the help text."""
    lines = help_text.rstrip("\n").split("\n")
    description = lines[0]
    out, heading, body = [], None, []
    for line in lines[1:]:
        match = re.match(r"^([a-z][a-z ]*):(.*)$", line)
        if match:
            if heading is not None:
                out.append((heading, body))
            heading, body = match.group(1), ([match.group(2).strip()] if match.group(2).strip() else [])
        elif heading is not None and line.strip():
            body.append(line)
    if heading is not None:
        out.append((heading, body))
    return description, out


def items(body):
    """Two-column entries ("  --opt ARG   what it does" and its indented continuation lines)."""
    entries = []
    option = r"--[\w-]+(?: [A-Z][\w=.]*)?"
    for line in body:
        match = re.match(rf"^  ({option}(?:, {option})*)\s+(.*)$", line) or re.match(r"^  (\S+)\s+(.*)$", line)
        if match and not line.startswith("   "):
            entries.append([match.group(1), match.group(2)])
        elif entries:
            entries[-1][1] = (entries[-1][1] + " " + line.strip()).strip()
    return entries


def main():
    exe, out_path, version = sys.argv[1:4]
    help_text = subprocess.run([exe, "--help"], check=True, capture_output=True, text=True).stdout
    description, sections = blocks(help_text)
    name, _, what = description.partition(":")
    # A reproducible build sets SOURCE_DATE_EPOCH; the page's date is then the same on every build.
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    when = datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch else datetime.datetime.now()
    date = when.date().isoformat()
    page = [f'.TH GYROSPHERE 1 "{date}" "gyrosphere {version}" "User Commands"',
            ".SH NAME", f"{roff(name.strip())} \\- {roff(what.strip())}"]
    for heading, body in sections:
        if heading == "usage":
            page += [".SH SYNOPSIS", ".nf"]
            page += [roff(line[2:] if line.startswith("  ") else line) for line in body]
            page.append(".fi")
        elif heading in ("options", "presets"):
            page.append(".SH " + heading.upper())
            entries = [line for line in body if line.startswith(" ")]
            notes = [line for line in body if not line.startswith(" ")]  # plain text after the entries
            for term, text in items(entries):
                page += [".TP", "\\fB" + roff(term) + "\\fR", roff(text)]
            if notes:
                page += [".PP", roff(" ".join(notes))]
        elif heading == "exit codes":
            page.append(".SH EXIT STATUS")
            text = " ".join(line.strip() for line in body)
            for code in re.split(r";\s*(?=\d+ )", text):
                number, _, meaning = code.strip().partition(" ")
                page += [".TP", "\\fB" + number + "\\fR", roff(meaning.strip())]
        else:
            page.append(".SH " + roff(heading.upper()))
            page += [roff(line.strip()) for line in body]
    page.append(".SH FILES")
    for path, text in FILES:
        page += [".TP", "\\fI" + roff(path) + "\\fR", roff(text)]
    page.append(".SH EXAMPLES")
    for text, command in EXAMPLES:
        page += [".PP", roff(text), ".PP", ".RS", "\\fB" + roff(command) + "\\fR", ".RE"]
    page += [".SH SEE ALSO", "The README and docs/model.md of the source tree: the model, its conventions and every check."]
    with open(out_path, "w", encoding="utf-8") as f:
        f.write("\n".join(page) + "\n")


if __name__ == "__main__":
    main()
