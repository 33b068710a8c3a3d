#!/usr/bin/env python3
"""Every text of the sources is translated, and the program speaks the user's language.

1. lupdate, run over the sources as the build's update_translations target runs it, finds no
   text that a .ts file lacks or leaves unfinished, and no .ts file keeps a text the sources no
   longer have.
2. gyrosphere started with LANG=de_DE.UTF-8 (under xvfb-run) opens a window with the German
   title, and with LANG=C.UTF-8 the English one.

usage: translation_check.py SOURCE_DIR GYROSPHERE LUPDATE [LUPDATE_ARG...]
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET


def messages(ts_path):
    """(context, source) -> translation state: 'done', 'unfinished' or 'vanished'/'obsolete'."""
    out = {}
    for ctx in ET.parse(ts_path).getroot().iter("context"):
        name = ctx.findtext("name")
        for m in ctx.iter("message"):
            tr = m.find("translation")
            forms = [f.text or "" for f in tr.iter("numerusform")] or [tr.text or ""]
            state = tr.get("type") or ("done" if all(f.strip() for f in forms) else "unfinished")
            out[(name, m.findtext("source"))] = state
    return out


def check_sources(source_dir, lupdate, args):
    failures = 0
    folder = os.path.join(source_dir, "translations")
    shipped = sorted(f for f in os.listdir(folder) if f.endswith(".ts"))
    if not shipped:
        print("FAIL no translation ships in translations/")
        return 1
    with tempfile.TemporaryDirectory() as work:
        for name in shipped:
            fresh = os.path.join(work, name)
            shutil.copy(os.path.join(folder, name), fresh)
            run = subprocess.run([lupdate, *args, "-ts", fresh], cwd=source_dir, capture_output=True, text=True)
            if run.returncode != 0:
                print(f"FAIL lupdate: {run.stderr.strip()}")
                return 1
            now, before = messages(fresh), messages(os.path.join(folder, name))
            missing = [k for k, s in now.items() if s == "unfinished"]
            gone = [k for k, s in now.items() if s in ("vanished", "obsolete")]
            for ctx, src in missing:
                print(f"FAIL {name}: not translated [{ctx}] {src[:90]!r}")
            for ctx, src in gone:
                print(f"FAIL {name}: the sources no longer have [{ctx}] {src[:90]!r} (run the update_translations target)")
            done = sum(1 for s in now.values() if s == "done")
            ok = not missing and not gone and done == len(before)
            failures += 0 if ok else 1
            print(("ok   " if ok else "FAIL ") + f"{name}: {done} of {len(now)} texts of the sources translated")
    return failures


def window_title(exe, lang, work):
    """The title of the window gyrosphere opens under LANG=lang, or None within 60 s."""
    work = os.path.join(work, lang)
    os.makedirs(work)
    env = dict(os.environ, LANG=lang, LANGUAGE="", HOME=work, XDG_CONFIG_HOME=os.path.join(work, "config"))
    env.pop("LC_ALL", None)
    env.pop("LC_MESSAGES", None)
    app = subprocess.Popen([exe, "--preset", "case1"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            tree = subprocess.run(["xwininfo", "-root", "-tree"], capture_output=True, text=True).stdout
            for line in tree.splitlines():
                if "gyrosphere:" in line and '"' in line:
                    return line.split('"')[1]
            if app.poll() is not None:
                print(f"     gyrosphere exited with {app.returncode}: {app.stderr.read().decode(errors='replace').strip()}")
                return None
            time.sleep(0.25)
        return None
    finally:
        app.terminate()
        try:
            app.wait(20)
        except subprocess.TimeoutExpired:
            app.kill()


def check_window(exe):
    failures = 0
    with tempfile.TemporaryDirectory() as work:
        for lang, wanted in (("de_DE.UTF-8", "gyrosphere: ein kreiselgetriebener Kugelroboter"),
                             ("C.UTF-8", "gyrosphere: a gyro-driven spherical robot")):
            title = window_title(exe, lang, work)
            ok = title == wanted
            failures += 0 if ok else 1
            print(("ok   " if ok else "FAIL ") + f"LANG={lang}: the window is titled {title!r}")
    return failures


def main():
    source_dir, exe, lupdate, args = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    failures = check_sources(source_dir, lupdate, args) + check_window(exe)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
