#!/usr/bin/env python3
"""The Python module's benchmark: what a run costs from Python against the same run in C++, the
cost of a call of a controller written in Python, and the steps a second of gyrosphere.Env.
Medians over repeated runs (the machines are shared and noisy), the Python and C++ runs
alternated; each figure is printed beside its target, MISS where it misses it, and the run ends
with "N of M targets met".

usage: cmake --build build --target bench_python
       (or PYTHONPATH=build/python python3 python/bench/bench_python.py)
"""
import os
import statistics
import time

import numpy as np

import gyrosphere

REPEATS = 7


class Targets:
    def __init__(self):
        self.met = self.total = 0

    def check(self, ok):
        self.total += 1
        self.met += bool(ok)
        return "met" if ok else "MISS"


def wall(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def alternated(a, b, repeats=REPEATS):
    """Medians of a's and b's wall times, run one after the other `repeats` times."""
    ta, tb = [], []
    for _ in range(repeats):
        ta.append(wall(a))
        tb.append(wall(b))
    return statistics.median(ta), statistics.median(tb)


def case3_from_python(targets):
    p = gyrosphere.preset("case3")
    duration = next(x["duration"] for x in gyrosphere.presets() if x["name"] == "case3")
    py_s, cpp_s = [], []
    for _ in range(REPEATS):
        py_s.append(wall(lambda: gyrosphere.Simulation(p, rtol=1e-8, atol=1e-10).run(duration)))
        cpp_s.append(gyrosphere._cpp_run_seconds(p, duration, rtol=1e-8, atol=1e-10))
    py_med, cpp_med = statistics.median(py_s), statistics.median(cpp_s)
    ratio = py_med / cpp_med
    print(f"Case 3 ({duration:g} s), dopri5, rtol 1e-8, atol 1e-10, samples each 0.01 s:")
    print(f"  from Python, Simulation.run (a Result of every sample) {py_med * 1e3:8.1f} ms")
    print(f"  in C++ in this process (samples counted)               {cpp_med * 1e3:8.1f} ms")
    print(f"  ratio                                                  {ratio:8.2f}     target <= 1.2: {targets.check(ratio <= 1.2)}")


def controller_call_overhead(targets):
    p = gyrosphere.preset("case3")
    duration, rate = 10.0, 1000.0
    torque = (0.0, 0.02, 0.0)
    calls = [0]

    def counting(t, obs):
        calls[0] += 1
        return torque

    def constant(t, obs):
        return torque

    sim = gyrosphere.Simulation(p, rtol=1e-8, atol=1e-10)
    sim.set_controller(counting, rate=rate)
    sim.run(duration)
    n = calls[0]

    def python_run():
        s = gyrosphere.Simulation(p, rtol=1e-8, atol=1e-10)
        s.set_controller(constant, rate=rate)
        s.run(duration)

    def cpp_run():
        s = gyrosphere.Simulation(p, rtol=1e-8, atol=1e-10)
        s.set_controller(torque, rate=rate)  # the same torque held by the program's own controller
        s.run(duration)

    py_med, cpp_med = alternated(python_run, cpp_run)
    per_call = (py_med - cpp_med) / n * 1e6
    print(f"\na controller's call, Case 3 for {duration:g} s at {rate:g} Hz ({n} calls), a constant torque:")
    print(f"  Python function                 {py_med * 1e3:8.1f} ms")
    print(f"  the program's own controller    {cpp_med * 1e3:8.1f} ms")
    print(f"  overhead of a Python call       {per_call:8.2f} us   target < 5 us: {targets.check(0 <= per_call < 5)}")


def env_steps(targets):
    env = gyrosphere.Env(task="goal")
    action = np.zeros(3)
    n = 20000

    def episodes():
        env.reset(seed=1)
        for _ in range(n):
            obs, reward, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                env.reset()

    rates = [n / wall(episodes) for _ in range(REPEATS)]
    rate = statistics.median(rates)
    print(f"\nEnv(task=\"goal\").step, {env.control_period * 1e3:g} ms of motion each, rtol 1e-8, a zero action, "
          f"{n} steps (resets included):")
    print(f"  {rate:8.0f} steps/s   target >= 20,000: {targets.check(rate >= 20000)}")


def main():
    load = os.getloadavg()
    print(f"gyrosphere Python module benchmark (medians of {REPEATS}); {os.cpu_count()} cores, "
          f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}\n")
    targets = Targets()
    case3_from_python(targets)
    controller_call_overhead(targets)
    env_steps(targets)
    print(f"\n{targets.met} of {targets.total} targets met")


if __name__ == "__main__":
    main()
