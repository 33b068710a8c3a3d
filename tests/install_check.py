#!/usr/bin/env python3
"""Installs gyrosphere into a scratch prefix and checks it like a distribution would: the files
in their places, desktop-file-validate and appstreamcli on them, the man page against --help,
an installed run that finds its presets and loads no window library, the window's library found
in lib/gyrosphere by --figures, the Python module importable from the installed tree; then the
Debian package: built by cpack, unpacked with dpkg -x, its dependencies computed from the binary,
and a run from the unpacked tree.

usage: install_check.py BUILD-DIR
"""
import glob
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

APP_ID = "org.gyrosphere.gyrosphere"
failures = []
BUILD = ""


def expect(ok, text):
    print(("ok   " if ok else "FAIL ") + text)
    if not ok:
        failures.append(text)


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, timeout=300, **kw)


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", head[16:24])


def check_tree(root, label):
    exe = os.path.join(root, "bin", "gyrosphere")
    share = os.path.join(root, "share")
    desktop = os.path.join(share, "applications", APP_ID + ".desktop")
    metainfo = os.path.join(share, "metainfo", APP_ID + ".metainfo.xml")
    manpage = os.path.join(share, "man", "man1", "gyrosphere.1")
    for path in (exe, desktop, metainfo, manpage, os.path.join(share, "icons", "hicolor", "scalable", "apps", APP_ID + ".svg")):
        expect(os.path.isfile(path), f"{label}: {os.path.relpath(path, root)} installed")
    for size in (64, 256):
        png = os.path.join(share, "icons", "hicolor", f"{size}x{size}", "apps", APP_ID + ".png")
        expect(os.path.isfile(png) and png_size(png) == (size, size), f"{label}: {size}x{size} PNG icon of {size} px")
    presets = sorted(os.listdir(os.path.join(share, "gyrosphere", "presets")))
    expect(presets == ["case1.json", "case2.json", "case3-goal.json", "case3.json", "free.json"], f"{label}: presets installed as data ({presets})")

    out = run(["desktop-file-validate", desktop])
    expect(out.returncode == 0 and not (out.stdout + out.stderr).strip(),
           f"{label}: desktop-file-validate reports nothing{(': ' + out.stdout + out.stderr) if (out.stdout + out.stderr).strip() else ''}")
    out = run(["appstreamcli", "validate", "--no-net", "--pedantic", metainfo])
    issues = [l for l in out.stdout.splitlines() if re.match(r"^[EWIP]:", l)]
    expect(out.returncode == 0 and not issues, f"{label}: appstreamcli validate --no-net --pedantic reports nothing {issues}")

    help_text = run([exe, "--help"]).stdout
    page = open(manpage, encoding="utf-8").read().replace("\\-", "-")
    options = sorted(set(re.findall(r"--[a-z][a-z-]+", help_text)))
    missing = [o for o in options if o not in page]
    expect(len(options) > 15 and not missing, f"{label}: the man page has all {len(options)} options of --help (missing {missing})")
    codes = re.findall(r"(\d) [a-z]", help_text.split("exit codes:")[1]) if "exit codes:" in help_text else []
    expect(codes and all(f"\\fB{c}\\fR" in open(manpage).read() for c in codes), f"{label}: the man page lists exit codes {codes}")
    out = run(["groff", "-man", "-Tutf8", "-ww", "-z", manpage])
    expect(out.returncode == 0 and not out.stderr.strip(), f"{label}: groff renders the man page without warnings {out.stderr.strip()}")

    private = os.path.join(root, "lib", "gyrosphere")
    for name in ("libgyrosphere-core.so", "libgyrosphere-files.so", "libgyrosphere-window.so"):
        expect(os.path.isfile(os.path.join(private, name)), f"{label}: lib/gyrosphere/{name} installed")
    for binary in (exe, os.path.join(private, "libgyrosphere-window.so")):
        out = run(["ldd", binary])
        missing = [l.strip() for l in out.stdout.splitlines() if "not found" in l]
        expect(out.returncode == 0 and not missing, f"{label}: every library of {os.path.relpath(binary, root)} is found {missing}")

    check_python_module(root, label)

    with tempfile.TemporaryDirectory() as work:
        env = dict(os.environ, LD_DEBUG="libs")
        out = run([exe, "--headless", "--preset", "case1", "--duration", "1", "--csv", os.path.join(work, "c.csv")], cwd=work, env=env)
        expect(out.returncode == 0 and "finished at t = 1 s" in out.stdout, f"{label}: installed --headless --preset case1 runs")
        loaded = re.findall(r"calling init: (\S+)", out.stderr)
        window = [os.path.basename(l) for l in loaded if re.search(r"Qt6(Gui|Widgets|3D)|qcustomplot|gyrosphere-window", l)]
        expect(any("libgyrosphere-core.so" in l for l in loaded) and not window,
               f"{label}: the headless run loads its own libraries and no window library {window}")
        env = dict(os.environ, QT_QPA_PLATFORM="offscreen", LD_DEBUG="libs")
        figures = os.path.join(work, "figures")
        out = run([exe, "--headless", "--preset", "case1", "--duration", "0.5", "--figures", figures], cwd=work, env=env)
        pngs = sorted(f for f in os.listdir(figures) if f.endswith(".png")) if os.path.isdir(figures) else []
        window = [os.path.realpath(l) for l in re.findall(r"calling init: (\S+)", out.stderr) if l.endswith("libgyrosphere-window.so")]
        expect(out.returncode == 0 and len(pngs) >= 5 and window and window[0].startswith(os.path.realpath(private)),
               f"{label}: --figures finds the window's library in lib/gyrosphere and draws {pngs} {window}")
        # A lab's own preset, dropped into the installed folder, is found by name.
        case1 = open(os.path.join(share, "gyrosphere", "presets", "case1.json"), encoding="utf-8").read()
        lab = re.sub(r'"name"\s*:\s*"case1"', '"name": "lab"', case1)
        with open(os.path.join(share, "gyrosphere", "presets", "lab.json"), "w", encoding="utf-8") as f:
            f.write(lab)
        out = run([exe, "--headless", "--preset", "lab", "--duration", "0.5"], cwd=work)
        expect(out.returncode == 0 and "gyrosphere lab:" in out.stdout, f"{label}: a preset added to share/gyrosphere/presets runs ({out.stderr.strip()})")
        check_python_presets(root, label)
        os.remove(os.path.join(share, "gyrosphere", "presets", "lab.json"))


def check_python_module(root, label):
    """The Python module in the interpreter's package folder (Debian's dist-packages), importable from there and running on the
    installed libraries (when the build made it: pybind11 and NumPy found)."""
    built = glob.glob(os.path.join(BUILD, "python", "gyrosphere.cpython-*.so"))
    if not built:
        print(f"skip {label}: the build made no Python module")
        return
    cache = open(os.path.join(BUILD, "CMakeCache.txt"), encoding="utf-8").read()
    python = re.search(r"^GYRO_PYTHON:FILEPATH=(.*)$", cache, re.M).group(1)
    where = re.search(r"^GYRO_INSTALL_PYTHONDIR:STRING=(.*)$", cache, re.M).group(1)
    folder = os.path.join(root, where)
    installed = glob.glob(os.path.join(folder, "gyrosphere.cpython-*.so"))
    expect([os.path.basename(f) for f in installed] == [os.path.basename(built[0])],
           f"{label}: {where}/{os.path.basename(built[0])} installed ({installed})")
    if not installed:
        return
    script = ("import gyrosphere, os; r = gyrosphere.Simulation(gyrosphere.preset('case1')).run(0.5); "
              "print(len(r), r.status, os.path.realpath(gyrosphere.__file__))")
    env = dict(os.environ, PYTHONPATH=folder, LD_DEBUG="libs")
    out = run([python, "-c", script], env=env, cwd=root)
    loaded = [os.path.realpath(l) for l in re.findall(r"calling init: (\S+)", out.stderr) if "libgyrosphere" in l]
    private = os.path.realpath(os.path.join(root, "lib", "gyrosphere"))
    expect(out.returncode == 0 and out.stdout.split()[:2] == ["51", "finished"]
           and out.stdout.split()[2].startswith(os.path.realpath(folder)),
           f"{label}: the installed Python module imports and runs ({out.stdout.strip()} {out.stderr.strip()[-300:] if out.returncode else ''})")
    expect(loaded and all(l.startswith(private) for l in loaded),
           f"{label}: the Python module loads the installed lib/gyrosphere libraries {loaded}")
    # The README's and python.md's first line, as a user types it.
    out = run([python, "-c", "import gyrosphere; print(gyrosphere.preset('case1'))"], env=dict(os.environ, PYTHONPATH=folder),
              cwd=root)
    expect(out.returncode == 0 and out.stdout.startswith("Parameters(preset 'case1'):") and "theta_dot0 = " in out.stdout,
           f"{label}: print(gyrosphere.preset('case1')) from the installed module ({out.stdout[:80]} {out.stderr.strip()[-300:]})")


def check_python_presets(root, label):
    """The installed module reads its own prefix's presets (the lab's preset is there); the build tree's module reads the
    compiled-in ones only, never those of an installation (python3's executable says nothing of either)."""
    cache = open(os.path.join(BUILD, "CMakeCache.txt"), encoding="utf-8").read()
    python = re.search(r"^GYRO_PYTHON:FILEPATH=(.*)$", cache, re.M)
    where = re.search(r"^GYRO_INSTALL_PYTHONDIR:STRING=(.*)$", cache, re.M)
    if not python or not where or not glob.glob(os.path.join(BUILD, "python", "gyrosphere.cpython-*.so")):
        return
    script = ("import gyrosphere\ntry:\n    print(gyrosphere.preset('lab')['theta_dot0'])\n"
              "except KeyError as e:\n    print('refused:', e)")
    for folder, found in ((os.path.join(root, where.group(1)), True), (os.path.join(BUILD, "python"), False)):
        out = run([python.group(1), "-c", script], env=dict(os.environ, PYTHONPATH=folder), cwd=root)
        said = out.stdout.strip()
        expect(out.returncode == 0 and (said.startswith("refused:") != found),
               f"{label}: the module in {os.path.relpath(folder, root) if found else 'the build tree'} "
               f"{'finds' if found else 'does not take'} the installed lab preset ({said} {out.stderr.strip()[-300:]})")


def main():
    global BUILD
    build = BUILD = os.path.abspath(sys.argv[1])
    with tempfile.TemporaryDirectory() as scratch:
        prefix = os.path.join(scratch, "prefix")
        out = run(["cmake", "--install", build, "--prefix", prefix])
        expect(out.returncode == 0, "cmake --install --prefix " + (out.stderr.strip() or "ok"))
        if out.returncode == 0:
            check_tree(prefix, "install")

        packages = os.path.join(scratch, "packages")
        out = run(["cpack", "-G", "DEB", "-B", packages], cwd=build)
        debs = [f for f in os.listdir(packages) if f.endswith(".deb")] if os.path.isdir(packages) else []
        expect(out.returncode == 0 and len(debs) == 1, f"cpack -G DEB makes one package {debs} {out.stderr.strip()[-300:]}")
        if len(debs) == 1:
            deb = os.path.join(packages, debs[0])
            depends = run(["dpkg-deb", "-f", deb, "Depends"]).stdout.strip()
            expect("libqt6widgets6" in depends and "libqt63dcore6" in depends and "libqcustomplot" in depends,
                   f"the package's dependencies come from the binary: {depends}")
            if glob.glob(os.path.join(build, "python", "gyrosphere.cpython-*.so")):
                suggests = run(["dpkg-deb", "-f", deb, "Suggests"]).stdout.strip()
                expect("python3-numpy" in suggests and "python3 (>= 3." in suggests,
                       f"the package suggests what its Python module needs: {suggests}")
            root = os.path.join(scratch, "root")
            out = run(["dpkg", "-x", deb, root])
            expect(out.returncode == 0, "dpkg -x unpacks the package")
            check_tree(os.path.join(root, "usr"), "package")
    print(f"install check: {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
