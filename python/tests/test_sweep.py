"""Sweeps: the program's own runner from Python, its folder the command line's."""
import os

import numpy as np
import pytest

import gyrosphere
from conftest import run_program

WALL = "wall_time_s"


def same_tables(ours, theirs):
    """sweep.csv's columns equal, the wall times aside."""
    assert set(ours) == set(theirs)
    for name in ours:
        if name == WALL:
            continue
        if ours[name].dtype == np.float64:
            assert np.array_equal(ours[name], theirs[name], equal_nan=True), name
        else:
            assert list(ours[name]) == list(theirs[name]), name


def test_a_sweep_is_the_command_lines(program, tmp_path):
    own = str(tmp_path / "module")
    table = gyrosphere.sweep({"K1": [0.5, 1, 2]}, preset="case2", duration=1, jobs=2, out_dir=own)
    cli = str(tmp_path / "cli")
    code, err = run_program(program, "--preset", "case2", "--duration", "1", "--sweep", "K1=0.5,1,2", "--jobs", "2",
                            "--out-dir", cli)
    assert code == 0, err
    columns = table["columns"]
    assert list(columns["run"]) == ["run-001", "run-002", "run-003"]
    assert np.array_equal(columns["K1"], [0.5, 1, 2]) and columns["K1"].dtype == np.float64
    assert list(columns["status"]) == ["finished"] * 3
    same_tables(columns, gyrosphere.read_sweep(cli)["columns"])
    for run in table["runs"]:
        assert open(run["csv"], "rb").read() == open(os.path.join(cli, run["run"] + ".csv"), "rb").read()
        assert os.path.isfile(run["session"])
    # A run's session replays its CSV.
    first = table["runs"][0]
    replayed = gyrosphere.replay(gyrosphere.load_session(first["session"]))
    assert replayed["t"][-1] == 1.0 and replayed.summary["parameters"]["K1"] == "0.5"


def test_an_unphysical_combination_is_refused_before_any_run(tmp_path):
    out = tmp_path / "refused"
    with pytest.raises(ValueError, match="mu_k"):
        gyrosphere.sweep({"mu": [0.5, 0.1]}, preset="case2", duration=0.1, out_dir=str(out))
    assert not out.exists() or not any(out.iterdir())
    with pytest.raises(ValueError, match="out_dir"):
        gyrosphere.sweep({"K1": [1]}, preset="case2", duration=0.1)


def test_a_seeded_random_plan_is_the_command_lines(program, tmp_path):
    own = str(tmp_path / "module")
    table = gyrosphere.sweep(samples={"mu": (0.4, 0.8), "R2": "sphere:0:0.005"}, runs=4, seed=7, preset="case2",
                             duration=0.5, jobs=2, out_dir=own)
    cli = str(tmp_path / "cli")
    code, err = run_program(program, "--preset", "case2", "--duration", "0.5", "--sample", "mu=0.4:0.8", "--sample",
                            "R2=sphere:0:0.005", "--runs", "4", "--seed", "7", "--jobs", "2", "--out-dir", cli)
    assert code == 0, err
    columns = table["columns"]
    assert len(columns["run"]) == 4 and ((0.4 <= columns["mu"]) & (columns["mu"] <= 0.8)).all()
    assert {"R2_x", "R2_y", "R2_z"} <= set(columns)
    same_tables(columns, gyrosphere.read_sweep(cli)["columns"])
    with pytest.raises(ValueError, match="runs = 0"):
        gyrosphere.sweep(samples={"mu": (0.4, 0.8)}, runs=0, out_dir=str(tmp_path / "none"))
