"""The paper's controller 2 (velocity feedback) as a controller script, with Case 2's gains.

    gyrosphere --preset case2 --controller-script examples/controller2.py
    gyrosphere --headless --preset case2 --controller-script examples/controller2.py --csv c2.csv

    # the same file from Python:
    ns = runpy.run_path("examples/controller2.py")
    sim.set_controller(ns["control"], rate=ns["RATE"])

tau2 = K1 C2^T (w10 - w_d) - K2 [C2^T w20]_(x, y, 0), N m in the case frame a^(2), where C2
takes case-frame components to inertial ones. The built-in controller 2
(core/control/feedback.cpp) is continuous; this one is sampled RATE times a second and its
torque held in between (a zero-order hold), so the two differ by the hold's error: the torque
by at most T max|dtau/dt| (T = 1/RATE), and the state by an error of first order in T
(docs/user/python.md says what was measured).

A script sees what the robot senses, never the parameters: the gains and the set-point are
Case 2's, written here.
"""
import numpy as np

RATE = 1000                       # Hz
K1, K2 = 1.0, 1.0                 # N m s/rad: shell-rate error gain, nutation damping gain
W_D = np.array([0.0, 1.0, 0.0])   # rad/s, inertial: rolls along +x at r |w| = 0.15 m/s
T_D = 5.0                         # s: from then on the wanted shell rate is zero


def control(t, obs):
    C2 = obs["case_frame"]
    desired = W_D if t < T_D else np.zeros(3)
    case_rate = C2.T @ obs["case_rate"]
    case_rate[2] = 0
    return K1 * (C2.T @ (obs["shell_rate"] - desired)) - K2 * case_rate
