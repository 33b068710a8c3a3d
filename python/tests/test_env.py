"""gyrosphere.Env, the goal task step by step: seeded and deterministic, its spaces' bounds, its
reward and its ends, the action clipped and held over a step as the program's own controller
holds a torque."""
import math

import numpy as np
import pytest

import gyrosphere


def episode(env, seed, actions):
    obs, info = env.reset(seed=seed)
    out = [(obs, 0.0, info["goal"])]
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        out.append((obs, reward, info["distance"]))
        if terminated or truncated:
            break
    return out


def test_the_same_seed_gives_the_same_episode_to_the_bit():
    space = gyrosphere.Env().action_space
    space.seed(3)
    actions = [space.sample() * 0.2 for _ in range(40)]
    a = episode(gyrosphere.Env(), 7, actions)
    b = episode(gyrosphere.Env(), 7, actions)
    assert len(a) == len(b) == 41
    for (oa, ra, ga), (ob, rb, gb) in zip(a, b):
        assert np.array_equal(oa, ob) and ra == rb and ga == gb
    env = gyrosphere.Env()
    episode(env, 99, actions[:5])
    again = episode(env, 7, actions)  # a seed given to reset starts its draws afresh
    assert all(np.array_equal(x[0], y[0]) for x, y in zip(a, again))
    other = episode(gyrosphere.Env(), 8, actions)
    assert other[0][2] != a[0][2], "another seed, another goal"
    assert not np.array_equal(other[-1][0], a[-1][0])


def test_the_goal_is_drawn_at_a_bearing_and_distance_from_the_seed():
    env = gyrosphere.Env(goal_distance=(0.5, 2.0))
    goals = []
    for seed in range(200):
        obs, info = env.reset(seed=seed)
        gx, gy = info["goal"]
        d = math.hypot(gx, gy)
        assert 0.5 <= d <= 2.0 and info["distance"] == pytest.approx(d, abs=1e-15)
        assert np.array_equal(obs[env.observation_layout["goal_offset"]], [gx, gy]), "the robot starts at the origin"
        goals.append(math.atan2(gy, gx))
    # 200 bearings uniform in [0, 2 pi): every quarter of the circle holds some 50 of them.
    quarters = np.histogram(np.mod(goals, 2 * np.pi), bins=4, range=(0, 2 * np.pi))[0]
    assert quarters.min() > 30, quarters
    obs, info = env.reset(options={"goal": (0.3, -0.4)})
    assert info["goal"] == (0.3, -0.4) and env.goal == (0.3, -0.4) and info["distance"] == pytest.approx(0.5)


def test_the_spaces_bounds():
    env = gyrosphere.Env(tau_max=0.5)
    act = env.action_space
    assert act.shape == (3,) and act.dtype == np.float64
    assert np.array_equal(act.low, [-0.5] * 3) and np.array_equal(act.high, [0.5] * 3)
    assert env.tau_max == 0.5 and env.parameters["tau_max"] == 0.5, "the model clips to the same limit"
    assert gyrosphere.Env().tau_max == 1.0, "Case 3 has no limit of its own: 1 N m"
    space = env.observation_space
    layout = env.observation_layout
    assert space.shape == (32,) and list(layout)[0] == "goal_offset"
    assert sum(s.stop - s.start for s in layout.values()) == 32
    assert np.all(space.high[layout["case_frame"]] == 1) and np.all(space.low[layout["shell_attitude"]] == -1)
    assert np.all(np.isinf(space.high[layout["position"]])) and np.all(space.high[layout["shell_rate"]] == 1e5)
    act.seed(5)
    draws = np.array([act.sample() for _ in range(500)])
    assert np.all(np.abs(draws) <= 0.5) and draws.min() < -0.45 and draws.max() > 0.45
    act.seed(5)
    assert np.array_equal(act.sample(), draws[0]), "seeded samples repeat"
    assert (0.5, 0, -0.5) in act and (0.6, 0, 0) not in act and not act.contains((0, 0))
    space.seed(1)
    assert space.sample().shape == (32,) and space.sample() in space
    obs, _ = env.reset(seed=2)
    for _ in range(30):
        obs, *_ = env.step(act.sample())
        assert obs in space
    frame = obs[layout["case_frame"]].reshape(3, 3)
    assert np.allclose(frame @ frame.T, np.eye(3), atol=1e-12)


def test_reward_is_the_distance_made_good_less_the_effort():
    env = gyrosphere.Env(action_cost=0.04, tau_max=0.5)
    obs, info = env.reset(seed=11)
    before = info["distance"]
    for k in range(20):
        a = (0.1, -0.3, 0.2)
        obs, reward, terminated, truncated, info = env.step(a)
        effort = 0.04 * 0.01 * ((0.1 / 0.5) ** 2 + (0.3 / 0.5) ** 2 + (0.2 / 0.5) ** 2)
        assert reward == pytest.approx(before - info["distance"] - effort, rel=0, abs=1e-15)
        assert info["distance"] == pytest.approx(np.hypot(*obs[:2]), abs=1e-15)
        assert info["t"] == pytest.approx((k + 1) * 0.01, abs=1e-15) and not (terminated or truncated)
        before = info["distance"]
    assert env.time == pytest.approx(0.2)


def test_arriving_terminates_with_the_arrival_reward():
    env = gyrosphere.Env(goal_radius=0.05, goal_speed=0.05, arrival_reward=2.0)
    obs, info = env.reset(options={"goal": (0.02, 0.0)})  # at rest, 2 cm from the goal
    obs, reward, terminated, truncated, info = env.step((0.0, 0.0, 0.0))
    assert terminated and not truncated and info["distance"] < 0.05 and info["speed"] < 0.05
    assert reward == pytest.approx(2.0 + 0.02 - info["distance"], abs=1e-15)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step((0, 0, 0))
    # Far from the goal, nothing ends before max_time; then the episode is truncated.
    env = gyrosphere.Env(max_time=0.05)
    env.reset(seed=1)
    ends = [env.step((0, 0, 0))[2:4] for _ in range(5)]
    assert ends == [(False, False)] * 4 + [(False, True)]


def test_a_run_that_stops_terminates_with_the_failure_penalty():
    # A torque far past what the contact holds lifts the shell off the floor at once.
    p = gyrosphere.preset("case3")
    env = gyrosphere.Env(params=p, tau_max=1e5, failure_penalty=3.0)
    env.reset(seed=1)
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step((0.0, 0.0, 1e5))
        if terminated:
            break
    assert terminated and not truncated and "stop" in info and reward < -2.0, info


def test_the_action_is_clipped_and_held_as_a_constant_torque_is():
    env = gyrosphere.Env(tau_max=0.3)
    env.reset(seed=4)
    clipped = [env.step((2.0, -0.2, -9.0)) for _ in range(50)]
    assert all(info["clipped"] for *_, info in clipped)
    env.reset(seed=4)
    inside = [env.step((0.3, -0.2, -0.3)) for _ in range(50)]
    assert not any(info["clipped"] for *_, info in inside)
    assert all(np.array_equal(a[0], b[0]) for a, b in zip(clipped, inside)), "clipped to the bit"
    # The action acts from the step's start: the same torque held by the program's own sampled
    # controller at 100 Hz over 0.5 s gives the same motion (the Env restarts the stepper once
    # more at each step's start, so the two agree to rounding, not to the bit).
    p = env.parameters
    sim = gyrosphere.Simulation(p, rtol=1e-8, atol=1e-10, sample_dt=0.01)
    sim.set_controller((0.3, -0.2, -0.3), rate=100)
    res = sim.run(0.5)
    obs = inside[-1][0]
    layout = env.observation_layout
    assert abs(res["x"][-1] - obs[layout["position"]][0]) < 1e-9 and abs(res["y"][-1] - obs[layout["position"]][1]) < 1e-9
    assert np.abs(res["x"][-1]) > 1e-4, "the torque moved the robot"
    assert np.abs(res["tau2_z"]).max() == pytest.approx(0.3)


def test_bad_input_is_refused_naming_the_field():
    with pytest.raises(ValueError, match="task = 'walk' is not allowed"):
        gyrosphere.Env(task="walk")
    with pytest.raises(ValueError, match=r"control_period = 0 is out of range"):
        gyrosphere.Env(control_period=0)
    with pytest.raises(ValueError, match="tau_max"):
        gyrosphere.Env(tau_max=-1)
    with pytest.raises(ValueError, match="goal_distance"):
        gyrosphere.Env(goal_distance=(2, 1))
    with pytest.raises(ValueError, match="rtol"):
        gyrosphere.Env(rtol=2.0)
    env = gyrosphere.Env()
    with pytest.raises(RuntimeError, match="reset"):
        env.step((0, 0, 0))
    env.reset(seed=1)
    with pytest.raises(TypeError, match="three motor torques"):
        env.step((0, 0))
    with pytest.raises(ValueError, match="not finite"):
        env.step((0, math.nan, 0))
    with pytest.raises(ValueError, match="option 'goals' is not known"):
        env.reset(options={"goals": (1, 1)})
