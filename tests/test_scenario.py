"""Scenario loading: the shipped files load; every kind of bad file gets one clear error."""

from pathlib import Path

import pytest

from ecosumo.cli import main
from ecosumo.errors import InputError
from ecosumo.scenario import TABLE1_RANGES, load_scenario

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_shipped_scenarios_load(path):
    s = load_scenario(path)
    assert s.drivers >= 2 and s.traffic and s.vehicles
    for t in s.traffic:
        assert t.trace.exists()


def test_paper_scenario_is_the_papers_design():
    s = load_scenario(ROOT / "scenarios" / "paper.toml")
    assert s.drivers == 1000
    assert s.ranges == TABLE1_RANGES
    assert {t.kind for t in s.traffic} == {"local", "highway"}
    assert all(t.date == "2007-05-24" for t in s.traffic)  # Thursday, the paper's "Day 4"
    assert len(s.vehicles) == 2


def _write(tmp_path, text: str) -> Path:
    p = tmp_path / "bad.toml"
    p.write_text(text)
    return p


GOOD = """
[study]
name = "t"
seed = 1
drivers = 10
vehicles = ["accord_table2"]

[[traffic]]
name = "udds"
trace = "{udds}"
"""


def _good(tmp_path, extra: str = "", **subs) -> Path:
    text = GOOD.format(udds=ROOT / "data" / "cycles" / "udds.csv") + extra
    for old, new in subs.items():
        text = text.replace(old, new)
    return _write(tmp_path, text)


def test_minimal_scenario_loads(tmp_path):
    s = load_scenario(_good(tmp_path))
    assert s.engine == "sumo" and s.step_s == 0.1


@pytest.mark.parametrize("extra, subs, needle", [
    ("\n[study2]\n", {}, "unknown table [study2]"),
    ("", {"seed = 1": "seed = 1\nseeed = 2"}, "unknown key study.seeed"),
    ("\n[drivers.ranges]\na_m_s2 = [2.0, 0.2]\n", {}, "drivers.ranges.a_m_s2"),
    ("\n[drivers.ranges]\nq_m = [1, 2]\n", {}, "drivers.ranges.q_m"),
    ("", {"udds.csv": "nope.csv"}, "traffic[0].trace"),
    ("", {"drivers = 10": "drivers = \"ten\""}, "study.drivers"),
    ("", {"\"accord_table2\"": "\"tesla\""}, "unknown vehicle 'tesla'"),
    ("\n[emissions]\nclasses.accord_table2 = [\"HBEFA9/nothing\"]\n", {}, "HBEFA4/PC_petrol_Euro-4"),
    ("\n[analysis]\ngpr_basis = \"cubic\"\n", {}, "analysis.gpr_basis"),
    ("", {"engine": "engine"} | {"seed = 1": "seed = 1\nengine = \"warp\""}, "study.engine"),
])
def test_bad_scenarios_name_the_key(tmp_path, extra, subs, needle):
    path = _good(tmp_path, extra, **subs)
    with pytest.raises(InputError) as info:
        load_scenario(path)
    assert needle in str(info.value)
    assert str(path) in str(info.value)


def test_invalid_toml_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="not valid TOML"):
        load_scenario(_write(tmp_path, "[study\nname="))


def test_cli_reports_bad_scenario_without_traceback(tmp_path, capsys):
    path = _good(tmp_path, "\n[drivers.ranges]\nT_s = [2.0, 0.8]\n")
    code = main(["run", str(path), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code != 0
    assert "drivers.ranges.T_s" in err and "Traceback" not in err
