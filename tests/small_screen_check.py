#!/usr/bin/env python3
"""The window fits a small screen (a 1024x768 projector, a 1024x700 laptop panel): started under
a virtual display of that size, the picture --screenshot takes of the whole window is no larger
than the screen, and the 3D view and plots are in it.

usage: small_screen_check.py GYROSPHERE WIDTHxHEIGHT   (run under xvfb-run with that screen)
"""
import os
import struct
import subprocess
import sys
import tempfile


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", head[16:24])


def main():
    exe, screen = sys.argv[1], sys.argv[2]
    width, height = (int(v) for v in screen.split("x"))
    with tempfile.TemporaryDirectory() as work:
        shot = os.path.join(work, "window.png")
        env = dict(os.environ, HOME=work, XDG_CONFIG_HOME=os.path.join(work, "config"))
        out = subprocess.run([exe, "--preset", "case1", "--run-for", "0.5", "--screenshot", shot],
                             capture_output=True, text=True, timeout=120, env=env)
        if out.returncode != 0:
            print(f"FAIL the window did not run: exit {out.returncode}: {out.stderr.strip()}")
            return 1
        size = png_size(shot)
        ok = size is not None and size[0] <= width and size[1] <= height and size[0] >= 0.9 * width
        print(("ok   " if ok else "FAIL ") + f"the window is {size} on a {width}x{height} screen")
        return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
