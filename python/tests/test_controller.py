"""Controllers written in Python: sampled at a fixed rate with the torque held, stopping the run
on an exception; the paper's controller 2 in Python against the built-in continuous one."""
import os
import runpy
import signal
import threading
import time
import traceback

import numpy as np
import pytest

import gyrosphere

CASE2 = gyrosphere.preset("case2")
DURATION = 8.0  # s: past t_d = 5 s, where omega_10d steps to zero


# core/control/feedback.cpp's law in Python, tau2 = K1 C2^T (w10 - w_d) - K2 [C2^T w20]_(x, y, 0):
# the example script's, whose gains and set-point are written in it as Case 2's.
CONTROLLER2 = runpy.run_path(os.path.join(os.path.dirname(__file__), "..", "..", "examples", "controller2.py"))


def test_the_example_law_has_case_2s_gains_and_set_point():
    assert (CONTROLLER2["K1"], CONTROLLER2["K2"], CONTROLLER2["T_D"]) == (CASE2["K1"], CASE2["K2"], CASE2["t_d"])
    assert list(CONTROLLER2["W_D"]) == list(CASE2["w_d"])


def sampled_run(rate):
    sim = gyrosphere.Simulation(CASE2)
    sim.set_controller(CONTROLLER2["control"], rate=rate)
    return sim.run(DURATION)


@pytest.fixture(scope="module")
def continuous():
    return gyrosphere.Simulation(CASE2).run(DURATION)


def test_python_controller_2_agrees_with_the_built_in_one(continuous):
    # A zero-order hold of period T differs from the continuous law by at most T max|dtau/dt|;
    # max|dtau/dt| is read off the continuous run (about 57 N m/s in tau2_y, near the start).
    # The state's difference comes from that torque error and, like it, is of first order in T:
    # halving T halves it (ratio 2 within 10 %). Measured at rate 1000: tau2 within 0.021 N m
    # (bound 0.057), w10 within 1.2e-3 rad/s, the centre within 5.7e-5 m.
    errors = {}
    for rate in (1000, 2000):
        res = sampled_run(rate)
        assert np.array_equal(res["t"], continuous["t"])
        period = 1.0 / rate
        for axis in "xyz":
            c = "tau2_" + axis
            slope = np.abs(np.diff(continuous[c]) / np.diff(continuous["t"])).max()
            assert np.abs(res[c] - continuous[c]).max() <= period * slope, (rate, c)
        errors[rate] = {c: np.abs(res[c] - continuous[c]).max() for c in ("x", "y", "w10x", "w10y", "w10z", "w20x", "w20y")}
    for c, e in errors[1000].items():
        ratio = e / errors[2000][c]
        assert 1.8 < ratio < 2.2, f"{c}: error {e:.3g} at 1000 Hz, {errors[2000][c]:.3g} at 2000 Hz (ratio {ratio:.3f})"
    assert errors[1000]["w10y"] < 2e-3 and errors[1000]["x"] < 1e-4


def test_the_controller_is_called_at_its_rate_with_the_observation():
    calls = []

    def law(t, obs):
        calls.append((t, obs))
        return (0.0, 0.0, 0.0)
    sim = gyrosphere.Simulation(CASE2)
    sim.set_controller(law, rate=200)
    res = sim.run(0.5)
    times = np.array([t for t, _ in calls])
    assert np.allclose(times, np.arange(len(times)) / 200.0, rtol=0, atol=1e-12) and len(times) >= 100
    obs = calls[-1][1]
    assert set(obs) == {"t", "shell_attitude", "case_attitude", "case_frame", "position", "velocity", "shell_rate",
                        "case_rate", "gyro_spin_rate"}
    assert obs["case_frame"].shape == (3, 3) and np.allclose(obs["case_frame"] @ obs["case_frame"].T, np.eye(3))
    assert np.abs(res["tau2_x"]).max() == 0 and np.abs(res["tau2_y"]).max() == 0


def test_an_exception_in_the_controller_stops_the_run_with_its_traceback():
    def failing(t, obs):
        if t >= 0.25:
            raise ZeroDivisionError("the law failed")
        return (0.0, 0.0, 0.0)
    sim = gyrosphere.Simulation(CASE2)
    sim.set_controller(failing, rate=100)
    with pytest.raises(ZeroDivisionError, match="the law failed") as raised:
        sim.run(1.0)
    assert "failing" in "".join(traceback.format_tb(raised.tb)), "the controller's frame is in the traceback"
    with pytest.raises(RuntimeError, match="Python error"):
        sim.run(1.0)
    with pytest.raises(RuntimeError, match="no session"):
        sim.session()


def test_giving_the_motor_back_starts_the_run_again_with_the_set_in_force():
    sim = gyrosphere.Simulation(CASE2)
    sim.run(0.3)
    sim.set("K1", 2.0)
    sim.set_controller(CONTROLLER2["control"], rate=500)
    sim.run(0.2)
    sim.set_controller(None)
    assert sim.time == 0
    res = sim.run(0.5)
    session = sim.session()
    assert session.parameters["K1"] == 2.0
    replayed = gyrosphere.replay(session)
    assert all(np.array_equal(replayed[c], res[c]) for c in res.columns)


def test_a_controller_cannot_call_its_own_simulation():
    sim = gyrosphere.Simulation(CASE2)

    def meddling(t, obs):
        if t > 0.1:
            sim.set("K1", 3.0)
        return (0.0, 0.0, 0.0)
    sim.set_controller(meddling, rate=100)
    with pytest.raises(RuntimeError, match="the Simulation is running"):
        sim.run(0.5)


def test_a_controller_returning_no_torque_is_a_type_error():
    sim = gyrosphere.Simulation(CASE2)
    with pytest.raises(TypeError, match="three motor torques"):
        sim.set_controller(lambda t, obs: (1.0, 2.0), rate=100)
    with pytest.raises(ValueError, match="rate"):
        gyrosphere.Simulation(CASE2).set_controller(lambda t, obs: (0, 0, 0), rate=0)


def test_ctrl_c_stops_a_run_with_keyboard_interrupt():
    # A run of 20,000 s would take minutes; SIGINT after 0.3 s ends it at once.
    sim = gyrosphere.Simulation(CASE2, sample_dt=1.0)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run(20000.0)
    timer.join()
    assert time.monotonic() - start < 3.0
