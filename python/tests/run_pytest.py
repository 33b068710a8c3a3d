#!/usr/bin/env python3
"""Runs the Python module's tests with pytest; a run that collects no test fails (pytest's exit
code 5 would otherwise pass unnoticed as "nothing wrong").

usage: run_pytest.py TESTS-DIR   (PYTHONPATH: the build's python folder)
"""
import sys

import pytest

code = pytest.main(["-q", "-p", "no:cacheprovider", sys.argv[1]])
if code == pytest.ExitCode.NO_TESTS_COLLECTED:
    print("run_pytest: no test was collected: the tests are missing or were not found", file=sys.stderr)
    sys.exit(1)
sys.exit(int(code))
