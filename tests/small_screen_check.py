#!/usr/bin/env python3
"""The window fits a small screen (a 1024x768 projector, a 1024x700 or 1366x768 laptop panel).

1. Started under a virtual display of that size, the picture --screenshot takes of the whole
   window is no larger than the screen, and nearly as wide (the 3D view and plots are in it).
2. Started as a user starts it the first time (a clean HOME, nothing remembered), the window with
   its frame lies on the screen: frame and position, read from X (xwininfo, xprop), so that the
   status bar is not below the screen's edge. With --wm openbox this is checked under a window
   manager (started and stopped here), which adds a title bar and places the window itself.
3. Under the window manager, the window moved (xdotool, as a hand drags it) and then F11:
   presentation covers the screen exactly, no pixel low (it had been left 20 px low, its bottom
   off the screen); Escape brings the framed window back where it was.

usage: small_screen_check.py GYROSPHERE WIDTHxHEIGHT [--wm openbox]   (under xvfb-run with that screen)
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", head[16:24])


def clean_env(work):
    return dict(os.environ, HOME=work, XDG_CONFIG_HOME=os.path.join(work, "config"),
                XDG_DATA_HOME=os.path.join(work, "data"))


def check_screenshot(exe, width, height):
    with tempfile.TemporaryDirectory() as work:
        shot = os.path.join(work, "window.png")
        out = subprocess.run([exe, "--preset", "case1", "--run-for", "0.5", "--screenshot", shot],
                             capture_output=True, text=True, timeout=120, env=clean_env(work))
        if out.returncode != 0:
            print(f"FAIL the window did not run: exit {out.returncode}: {out.stderr.strip()}")
            return False
        size = png_size(shot)
        ok = size is not None and size[0] <= width and size[1] <= height and size[0] >= 0.9 * width
        print(("ok   " if ok else "FAIL ") + f"the window's picture is {size} on a {width}x{height} screen")
        return ok


def window_of(pid, timeout=60):
    """The X window of process pid whose title is gyrosphere's, once it is mapped."""
    end = time.time() + timeout
    while time.time() < end:
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--pid", str(pid), "--name", "gyrosphere"],
                               capture_output=True, text=True)
        ids = found.stdout.split()
        if ids:
            return ids[0]
        time.sleep(0.2)
    return None


def frame_of(window):
    """(x, y, width, height) of the window with its frame: the inside from xwininfo (its absolute
    position; xdotool's adds the frame's offset once more under a window manager), the frame from
    _NET_FRAME_EXTENTS."""
    info = subprocess.run(["xwininfo", "-id", window], capture_output=True, text=True).stdout
    values = {}
    for key in ("Absolute upper-left X", "Absolute upper-left Y", "Width", "Height"):
        m = re.search(rf"{key}:\s*(-?\d+)", info)
        if not m:
            return None
        values[key] = int(m.group(1))
    x, y = values["Absolute upper-left X"], values["Absolute upper-left Y"]
    w, h = values["Width"], values["Height"]
    extents = subprocess.run(["xprop", "-id", window, "_NET_FRAME_EXTENTS"], capture_output=True, text=True).stdout
    left = right = top = bottom = 0
    m = re.search(r"=\s*(\d+),\s*(\d+),\s*(\d+),\s*(\d+)", extents)
    if m:
        left, right, top, bottom = (int(v) for v in m.groups())
    return x - left, y - top, w + left + right, h + top + bottom


def settled_inside(window):
    """(x, y, width, height) of the window's inside once it holds still for half a second."""
    last, end = None, time.time() + 8
    while time.time() < end:
        time.sleep(0.5)
        info = subprocess.run(["xwininfo", "-id", window], capture_output=True, text=True).stdout
        now = tuple(int(re.search(rf"{key}:\s*(-?\d+)", info).group(1))
                    for key in ("Absolute upper-left X", "Absolute upper-left Y", "Width", "Height"))
        if now == last:
            return now
        last = now
    return last


def check_presentation(window, width, height):
    subprocess.run(["xdotool", "windowsize", window, str(width * 3 // 4), str(height * 3 // 4)], check=False)
    subprocess.run(["xdotool", "windowmove", window, "40", "30"], check=False)
    settled_inside(window)
    before = frame_of(window)
    subprocess.run(["xdotool", "windowactivate", "--sync", window], check=False)
    subprocess.run(["xdotool", "key", "--window", window, "F11"], check=False)
    inside = settled_inside(window)
    ok = inside == (0, 0, width, height)
    print(("ok   " if ok else "FAIL ") + f"presenting after a move: the window's inside is {inside}, the screen (0, 0, {width}, {height})")
    subprocess.run(["xdotool", "key", "--window", window, "Escape"], check=False)
    settled_inside(window)
    frame = frame_of(window)
    back = frame == before
    print(("ok   " if back else "FAIL ") + f"after Escape the window with its frame is {frame}, as before F11 ({before})")
    return ok and back


def check_first_start(exe, width, height, wm):
    with tempfile.TemporaryDirectory() as work:
        env = clean_env(work)
        manager = None
        if wm:
            if shutil.which(wm) is None:
                print(f"FAIL the window manager {wm} is not installed")
                return False
            manager = subprocess.Popen([wm], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(1.0)
        app = subprocess.Popen([exe, "--preset", "case1"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        try:
            window = window_of(app.pid)
            if window is None:
                print("FAIL the window did not appear")
                return False
            # The window manager frames and places the window, and the window may then fit itself:
            # read the settled frame.
            frame, last, end = None, None, time.time() + 8
            while time.time() < end:
                time.sleep(0.5)
                frame = frame_of(window)
                if frame is not None and frame == last:
                    break
                last = frame
            if frame is None:
                print("FAIL the window's geometry could not be read")
                return False
            x, y, w, h = frame
            ok = x >= 0 and y >= 0 and x + w <= width and y + h <= height and w >= 0.9 * width
            under = f" under {wm}" if wm else " without a window manager"
            print(("ok   " if ok else "FAIL ") +
                  f"the first window with its frame is {w}x{h} at ({x}, {y}) on a {width}x{height} screen{under}")
            if wm:
                ok = check_presentation(window, width, height) and ok
            return ok
        finally:
            app.terminate()
            try:
                app.wait(timeout=20)
            except subprocess.TimeoutExpired:
                app.kill()
            if manager is not None:
                manager.terminate()
                manager.wait(timeout=10)


def main():
    exe, screen = sys.argv[1], sys.argv[2]
    wm = sys.argv[4] if len(sys.argv) > 4 and sys.argv[3] == "--wm" else None
    width, height = (int(v) for v in screen.split("x"))
    ok = check_first_start(exe, width, height, wm)
    if not wm:
        ok = check_screenshot(exe, width, height) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
