"""Shared by the module's tests: the program (GYROSPHERE_EXE, set by CTest) and how to run it."""
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def program():
    exe = os.environ.get("GYROSPHERE_EXE", "")
    if not os.access(exe, os.X_OK):
        pytest.fail("GYROSPHERE_EXE must name the built program (CTest sets it)")
    return exe


def run_program(exe, *args):
    """The program's exit code and standard error, for a headless run."""
    out = subprocess.run([exe, "--headless", *args], capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, QT_QPA_PLATFORM="offscreen"))
    return out.returncode, out.stderr
