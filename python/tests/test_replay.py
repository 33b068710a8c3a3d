"""Runs, sessions and replays: a script's run is replayed by its session to the bit, and the
module's replay of a session file writes the command line's CSV byte for byte."""
import os

import numpy as np
import pytest

import gyrosphere
from conftest import run_program


def joined(parts):
    return {c: np.concatenate([r[c] for r in parts]) for c in parts[0].columns}


def scripted_run():
    """Case 2 with a live change of mu at 0.7 s and of K1 at 1.25 s, advanced in four calls."""
    sim = gyrosphere.Simulation(gyrosphere.preset("case2"))
    parts = [sim.run(0.7)]
    sim.set("mu", 0.5)
    parts.append(sim.advance_to(1.25))
    sim.set("K1", 2.0)
    parts.append(sim.advance_to(1.6))
    parts.append(sim.advance_to(2.0))
    return sim, parts


def test_a_scripted_runs_session_replays_it_to_the_bit(tmp_path):
    sim, parts = scripted_run()
    ran = joined(parts)
    assert ran["t"][0] == 0 and ran["t"][-1] == 2.0 and len(ran["t"]) == 201
    session = sim.session()
    assert session.duration == 2.0
    changes = [c for c in session.timeline if c["set"]]
    assert [(c["t"], c["set"]) for c in changes] == [(0.7, {"mu": "0.5"}), (1.25, {"K1": "2"})]
    path = str(tmp_path / "run.session.json")
    session.save(path)
    for replayed in (gyrosphere.replay(session), gyrosphere.replay(gyrosphere.load_session(path))):
        for c in replayed.columns:
            assert np.array_equal(replayed[c], ran[c]), c
    kinds = [e["kind"] for e in gyrosphere.replay(session).events]
    assert kinds.count("parameter_change") == 2


def saved_session(tmp_path):
    """The scripted run's session file."""
    sim, _ = scripted_run()
    path = str(tmp_path / "run.session.json")
    sim.session().save(path)
    return path


def test_replay_is_the_command_lines_to_the_byte(program, tmp_path):
    path = saved_session(tmp_path)
    cli_csv = str(tmp_path / "cli.csv")
    code, err = run_program(program, "--session", path, "--csv", cli_csv)
    assert code == 0, err
    res = gyrosphere.replay(gyrosphere.load_session(path))
    own_csv = str(tmp_path / "module.csv")
    res.to_csv(own_csv)
    assert open(own_csv, "rb").read() == open(cli_csv, "rb").read()
    # The columns themselves, read back from the command line's text: each is the double it printed.
    table = np.genfromtxt(cli_csv, delimiter=",", names=True)
    for c in res.columns:
        printed = np.array([float(f"{v:.15g}") for v in res[c]])
        assert np.array_equal(printed, table[c]), c


def test_the_summary_is_the_command_lines(program, tmp_path):
    import json
    path = saved_session(tmp_path)
    summary_path = str(tmp_path / "summary.json")
    code, err = run_program(program, "--session", path, "--summary", summary_path)
    assert code == 0, err
    cli = json.load(open(summary_path))
    own = gyrosphere.replay(gyrosphere.load_session(path)).summary
    for doc in (cli, own):
        doc.pop("wall_time_s")
        doc.pop("session")
    assert own == cli


@pytest.mark.parametrize("preset,stepper,duration", [
    ("case1", "dopri5", 2.37), ("case3", "rkck54", 3.0), ("case2", "rk4", 1.5), ("case2", "bulirsch_stoer", 1.2),
    ("case1", "rkf78", 2.0),
])
def test_a_run_is_the_command_lines_to_the_byte(program, tmp_path, preset, stepper, duration):
    cli_csv = str(tmp_path / "cli.csv")
    code, err = run_program(program, "--preset", preset, "--stepper", stepper, "--duration", str(duration), "--csv", cli_csv)
    assert code == 0, err
    own_csv = str(tmp_path / "module.csv")
    gyrosphere.Simulation(gyrosphere.preset(preset), stepper=stepper).run(duration).to_csv(own_csv)
    assert open(own_csv, "rb").read() == open(cli_csv, "rb").read()


def test_a_bad_session_file_is_refused_naming_the_place(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"format": "gyrosphere-session", "version": 1}')
    with pytest.raises(ValueError, match=str(path)):
        gyrosphere.load_session(str(path))


def test_the_state_and_time_follow_the_run():
    sim = gyrosphere.Simulation(gyrosphere.preset("case1"))
    res = sim.run(0.5)
    assert sim.time == 0.5
    state = sim.state
    assert state["t"] == 0.5 and state["x"] == res["x"][-1] and state["energy"] == res["energy"][-1]
    with pytest.raises(ValueError, match="goes on to a later time"):
        sim.advance_to(0.2)
