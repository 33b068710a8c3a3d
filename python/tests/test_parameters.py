"""Parameters, presets and run settings: read and refused by the program's own tables, with the
command line's messages."""
import pytest

import gyrosphere
from conftest import run_program

ERROR = "gyrosphere: error: "


def program_refusal(program, *args):
    code, err = run_program(program, "--duration", "0.01", *args)
    assert code == 2, err
    line = err.strip().splitlines()[0]
    assert line.startswith(ERROR)
    return line[len(ERROR):]


@pytest.mark.parametrize("name,value,text", [
    ("mu", -1, "-1"),
    ("m1", 0, "0"),
    ("R2", (0, 0, 50), "0,0,50"),
    ("R2", (0, 0), "0,0"),
    ("friction_sliding", "maybe", "maybe"),
    ("controller", "pid", "pid"),
    ("K1", "0x10", "0x10"),
])
def test_a_refused_value_has_the_command_lines_message(program, name, value, text):
    p = gyrosphere.preset("case2")
    with pytest.raises(ValueError) as refused:
        p[name] = value
    assert str(refused.value) == program_refusal(program, "--preset", "case2", "--set", f"{name}={text}")


def test_a_set_refused_across_rows_has_the_command_lines_message(program):
    p = gyrosphere.preset("case2")
    p["mu"] = 0.1  # below mu_k = 0.3: each row allowed, the set not
    with pytest.raises(ValueError) as refused:
        gyrosphere.Simulation(p)
    assert str(refused.value) == program_refusal(program, "--preset", "case2", "--set", "mu=0.1")
    with pytest.raises(ValueError):
        p.check()


@pytest.mark.parametrize("option,setting,value", [
    ("--rtol", "rtol", 1.0), ("--atol", "atol", 0.0), ("--dt", "dt", 5.0), ("--sample-dt", "sample_dt", -0.01),
])
def test_a_refused_run_setting_has_the_run_setting_tables_message(program, option, setting, value):
    with pytest.raises(ValueError) as refused:
        gyrosphere.Simulation(gyrosphere.preset("case2"), **{setting: value})
    text = f"{value:g}" if value != 0 else "0"
    assert f"option {option}: {refused.value}" == program_refusal(program, option, text)


def test_an_unknown_stepper_is_refused_naming_the_allowed_ones(program):
    with pytest.raises(ValueError) as refused:
        gyrosphere.Simulation(gyrosphere.preset("case2"), stepper="euler")
    assert f"option --stepper: {refused.value}" == program_refusal(program, "--stepper", "euler")


def test_an_unknown_name_is_a_key_error_with_the_suggestion():
    p = gyrosphere.preset("case2")
    with pytest.raises(KeyError) as unknown:
        p["mux"]
    assert unknown.value.args[0] == "unknown parameter 'mux' (did you mean mu?); --list-params lists them all"
    with pytest.raises(KeyError):
        p["nonsense_name"] = 1
    with pytest.raises(KeyError) as preset:
        gyrosphere.preset("case9")
    assert "case1" in preset.value.args[0] and "case2" in preset.value.args[0]


def test_values_read_back_in_their_kinds():
    p = gyrosphere.preset("case2")
    p["mu"] = 0.2
    p["mu_k"] = 0.1
    p["R2"] = [0, 0, 0.01]
    p["friction_spin"] = False
    assert p["mu"] == 0.2 and p["R2"] == (0, 0, 0.01) and p["friction_spin"] is False
    assert p["controller"] == "feedback"
    q = p.copy()
    q["mu"] = 0.5
    assert p["mu"] == 0.2, "copy() is independent"
    assert "mu = 0.2" in repr(p) and "kg m^2" in repr(p)
    assert len(p) == len(p.keys()) == len(gyrosphere.parameter_table())
    assert dict(p.items())["K1"] == p["K1"]


def test_the_tables_are_the_programs():
    rows = {r["name"]: r for r in gyrosphere.parameter_table()}
    assert rows["mu"]["unit"] == "" and rows["r"]["unit"] == "m" and rows["J1"]["default"] == (0.015, 0.015, 0.015)
    assert rows["mu"]["applies"] == "live" and rows["m1"]["applies"] == "reset"
    assert {"name", "symbol", "unit", "default", "min", "max", "description", "applies"} <= set(rows["mu"])
    names = [p["name"] for p in gyrosphere.presets()]
    assert {"case1", "case2", "case3", "free"} <= set(names)
    settings = {s["name"] for s in gyrosphere.run_settings_table()}
    assert {"stepper", "rtol", "atol", "dt", "sample_dt", "duration"} <= settings


def test_a_reset_row_cannot_change_while_running():
    sim = gyrosphere.Simulation(gyrosphere.preset("case2"))
    sim.run(0.05)
    with pytest.raises(ValueError, match="applies only at a reset"):
        sim.set("m1", 2.0)
    with pytest.raises(ValueError, match="out of range"):
        sim.set("mu", -1)


def test_help_reads_as_a_manual():
    assert "docs/user/python.md" in gyrosphere.__doc__
    for item in ("preset", "presets", "parameter_table", "Simulation", "Result", "Session", "load_session", "replay",
                 "sweep", "read_sweep", "Parameters", "Env", "Box", "Observation"):
        doc = getattr(gyrosphere, item).__doc__
        assert doc and len(doc) > 60, item
