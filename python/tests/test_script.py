"""Controller scripts in the program (--controller-script): the same file as a module user's
controller, run by the embedded interpreter to the bit of set_controller; the script recorded in
the session and replayed only with --allow-script; a failing or too slow script stopped with its
traceback; the example controller 2 against the built-in one, the PD heading controller's turn."""
import json
import os
import runpy
import time

import numpy as np
import pytest

import gyrosphere
from conftest import run_program

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")
CONTROLLER2 = os.path.normpath(os.path.join(EXAMPLES, "controller2.py"))
PD_HEADING = os.path.normpath(os.path.join(EXAMPLES, "pd_heading.py"))


def columns(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {n: data[:, i] for i, n in enumerate(names)}


def script(tmp_path, text, name="law.py"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_a_script_run_headless_is_the_modules_run_of_the_same_file(program, tmp_path):
    # The program's interpreter and the module call the same law through the same observation
    # code at the same sample instants: the CSVs are the same to the byte.
    code, err = run_program(program, "--preset", "case2", "--duration", "2", "--controller-script", CONTROLLER2,
                            "--csv", str(tmp_path / "program.csv"))
    assert code == 0, err
    ns = runpy.run_path(CONTROLLER2)
    sim = gyrosphere.Simulation(gyrosphere.preset("case2"))
    sim.set_controller(ns["control"], rate=ns["RATE"])
    sim.run(2.0).to_csv(str(tmp_path / "module.csv"))
    assert (tmp_path / "program.csv").read_bytes() == (tmp_path / "module.csv").read_bytes()


def test_a_session_with_a_script_runs_only_with_allow_script_and_replays_to_the_bit(program, tmp_path):
    ran, session = str(tmp_path / "ran.csv"), str(tmp_path / "run.session.json")
    code, err = run_program(program, "--preset", "case2", "--duration", "1.5", "--controller-script", PD_HEADING,
                            "--csv", ran, "--save-session", session)
    assert code == 0, err
    with open(session) as f:
        recorded = json.load(f)["controller_script"]
    with open(PD_HEADING) as f:
        assert recorded == {"file": PD_HEADING, "source": f.read()}
    with pytest.raises(ValueError, match="driven by the controller script .* which is not run here"):
        gyrosphere.replay(gyrosphere.load_session(session))
    again = str(tmp_path / "again.csv")
    code, err = run_program(program, "--session", session, "--csv", again)
    assert code == 2 and "carries a controller script" in err and "--allow-script" in err, err
    assert not os.path.exists(again)
    code, err = run_program(program, "--session", session, "--allow-script", "--csv", again)
    assert code == 0, err
    with open(ran, "rb") as a, open(again, "rb") as b:
        assert a.read() == b.read()
    code, err = run_program(program, "--preset", "case2", "--allow-script")
    assert code == 2 and "--allow-script" in err and "--session" in err, err
    code, err = run_program(program, "--sweep", "K1=1,2", "--out-dir", str(tmp_path / "sweep"),
                            "--controller-script", PD_HEADING)
    assert code == 2 and "--controller-script does not apply to a sweep" in err, err


def test_controller_2_as_a_script_agrees_with_the_built_in_one(program, tmp_path):
    # The zero-order hold of period T misses the continuous torque by at most T max|dtau/dt|
    # (the slope read off the continuous run); over 8 s of Case 2 at 1000 Hz the module measured
    # 0.021 N m against a bound of 0.057 N m, the shell's rate within 1.2e-3 rad/s, the centre
    # within 6e-5 m (docs/user/python.md).
    code, err = run_program(program, "--preset", "case2", "--duration", "8", "--csv", str(tmp_path / "c.csv"))
    assert code == 0, err
    code, err = run_program(program, "--preset", "case2", "--duration", "8", "--controller-script", CONTROLLER2,
                            "--csv", str(tmp_path / "s.csv"))
    assert code == 0, err
    c, s = columns(str(tmp_path / "c.csv")), columns(str(tmp_path / "s.csv"))
    assert np.array_equal(c["t"], s["t"])
    period = 1.0 / runpy.run_path(CONTROLLER2)["RATE"]
    for axis in "xyz":
        name = "tau2_" + axis
        slope = np.abs(np.diff(c[name]) / np.diff(c["t"])).max()
        assert np.abs(s[name] - c[name]).max() <= period * slope, name
    assert np.abs(s["w10y"] - c["w10y"]).max() < 2e-3
    assert max(np.abs(s["x"] - c["x"]).max(), np.abs(s["y"] - c["y"]).max()) < 1e-4


def test_the_pd_heading_controller_turns_the_robot_to_its_goal(program, tmp_path):
    code, err = run_program(program, "--preset", "case2", "--duration", "12", "--controller-script", PD_HEADING,
                            "--csv", str(tmp_path / "h.csv"))
    assert code == 0, err
    r = columns(str(tmp_path / "h.csv"))
    # The heading of the centre's velocity: along +x until the turn at 3 s, then along +y. Measured:
    # within 1.7 deg of 0 over [1, 3] s, within 2 deg of 90 for good from 4.61 s (overshoot 0.4 deg),
    # within 0.6 deg over [6, 12] s, at 0.11 to 0.12 m/s (|w_d| = 1 rad/s, as Case 2's).
    t, heading = r["t"], np.degrees(np.arctan2(r["vy"], r["vx"]))
    speed = np.hypot(r["vx"], r["vy"])
    before = (t >= 1) & (t <= 3)
    assert np.abs(heading[before]).max() < 2.5 and np.all((0.1 < speed[before]) & (speed[before] < 0.13))
    off = np.where((t > 3) & (np.abs(heading - 90) >= 2))[0]
    assert t[off[-1] + 1] < 5.5
    settled = t >= 6
    assert np.abs(heading[settled] - 90).max() < 1.5 and np.all((0.1 < speed[settled]) & (speed[settled] < 0.13))


def test_an_exception_in_the_script_stops_the_run_with_its_traceback(program, tmp_path):
    path = script(tmp_path, "RATE = 100\n\n\ndef control(t, obs):\n    if t >= 0.5:\n        return 1 / 0\n"
                            "    return (0.0, 0.0, 0.0)\n")
    csv = str(tmp_path / "out.csv")
    code, err = run_program(program, "--preset", "case2", "--controller-script", path, "--csv", csv)
    assert code == 2, err
    assert "the controller script failed at t = 0.5 s" in err
    assert "Traceback (most recent call last)" in err and f'File "{path}", line 6, in control' in err
    assert "return 1 / 0" in err and "ZeroDivisionError: division by zero" in err
    assert not os.path.exists(csv) and not os.path.exists(csv + ".part")


def test_a_call_over_the_limit_is_stopped(program, tmp_path):
    path = script(tmp_path, "RATE = 100\n\ndef control(t, obs):\n    while t >= 0.2:\n        pass\n"
                            "    return (0.0, 0.0, 0.0)\n")
    start = time.monotonic()
    code, err = run_program(program, "--preset", "case2", "--controller-script", path)
    assert code == 2, err
    assert time.monotonic() - start < 3
    assert "failed at t = 0.2 s" in err and "took longer than 0.5 s" in err and "TimeoutError" in err, err


@pytest.mark.parametrize("text,message", [
    ("def control(t, obs):\n    return (0, 0, 0)\n", "defines no RATE"),
    ("RATE = 0\ndef control(t, obs):\n    return (0, 0, 0)\n", "RATE = 0 is out of range (allowed: a number in (0, 1e6] Hz)"),
    ("RATE = '200'\ndef control(t, obs):\n    return (0, 0, 0)\n", "RATE = '200' is not allowed"),
    ("RATE = 200\n", "defines no function control(t, obs)"),
    ("RATE = 200\ndef control(t, obs)\n    return (0, 0, 0)\n", "SyntaxError"),
    ("RATE = 200\ndef control(t, obs):\n    return (0, 0)\n", "it returns three motor torques"),
    ("RATE = 200\ndef control(t, obs):\n    return (0, float('nan'), 0)\n", "a torque that is not finite"),
    ("", "is empty"),
])
def test_a_bad_script_is_refused_naming_what_is_wrong(program, tmp_path, text, message):
    code, err = run_program(program, "--preset", "case2", "--duration", "0.1",
                            "--controller-script", script(tmp_path, text))
    assert code == 2 and message in err, err
