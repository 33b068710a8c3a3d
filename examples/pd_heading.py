"""A PD heading controller: the robot rolls along +x, and from t = T_TURN on along the heading
GOAL (90 degrees: +y); a proportional-derivative law on the measured heading corrects the
direction it is asked to roll in.

    gyrosphere --preset case2 --controller-script examples/pd_heading.py

The heading psi is the direction of the centre's velocity, atan2(v_y, v_x), smoothed by a
first-order filter of time constant TAU (the gyro's nutation makes the velocity's direction
wobble by several degrees at a few hertz); its rate is the filter's own. The wanted rolling
direction is the goal with a PD correction,

    phi = GOAL + KP (GOAL - psi) - KD dpsi/dt,

and rolling without slip along phi takes the shell rate w_d = W (-sin phi, cos phi, 0)
(v = w x r e_z). Controller 2's loop, tau2 = K1 C2^T (w10 - w_d) - K2 [C2^T w20]_(x, y, 0),
drives the shell to that rate. Until the robot rolls faster than V_MIN there is no heading to
measure; the filter starts at the goal. Each run starts with fresh globals.
"""
import math

import numpy as np

RATE = 200                 # Hz
W = 1.0                    # rad/s, the wanted shell rate's size (Case 2's |w_d|)
K1, K2 = 1.0, 1.0          # N m s/rad, as controller 2
KP, KD = 1.0, 0.5          # 1 and s: heading error and heading rate to the wanted direction
TAU = 0.3                  # s, the heading filter's time constant
T_TURN = 3.0               # s
GOAL = math.pi / 2         # rad, from +x toward +y
V_MIN = 0.02               # m/s: slower, the heading is not measured

heading = None             # rad, the filtered heading; None before the first call
heading_rate = 0.0         # rad/s, its rate
last_t = 0.0               # s, the last call's time


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def control(t, obs):
    global heading, heading_rate, last_t
    goal = 0.0 if t < T_TURN else GOAL
    if heading is None:
        heading = goal
    dt, last_t = t - last_t, t
    vx, vy = obs["velocity"][0], obs["velocity"][1]
    if math.hypot(vx, vy) >= V_MIN and dt > 0:
        step = wrap(math.atan2(vy, vx) - heading) * dt / TAU
        heading, heading_rate = wrap(heading + step), step / dt
    phi = goal + KP * wrap(goal - heading) - KD * heading_rate
    desired = W * np.array([-math.sin(phi), math.cos(phi), 0.0])
    C2 = obs["case_frame"]
    case_rate = C2.T @ obs["case_rate"]
    case_rate[2] = 0
    return K1 * (C2.T @ (obs["shell_rate"] - desired)) - K2 * case_rate
