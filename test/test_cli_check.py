"""``mpv check`` and scenario validation: every message of the CLI list."""

from __future__ import annotations

import textwrap

import pytest

from mpv_planner.cli.commands import CHECK_HEADER, main
from mpv_planner.errors import ScenarioError
from mpv_planner.model.scenario import load_scenario

GOOD = """
name: tiny
robot: planar_3dof
world_frame: base_link
start: {joint1: 0.0, joint2: 0.0, joint3: 0.0}
goal: {joint1: 1.0, joint2: 0.0, joint3: 0.0}
obstacles:
  - {name: a, type: box, size: [0.1, 0.1, 0.5], xyz: [0.0, 1.0, 0.25]}
changes:
  - {lock_joint: {joint: joint3, value: 0.0}}
  - {move_obstacle: {name: a, xyz: [0.0, 1.2, 0.25]}}
  - {limit_joint: {joint: joint2, lower: -1.0, upper: 1.0}}
"""


def _write(tmp_path, text: str):
    f = tmp_path / "scenario.yaml"
    f.write_text(textwrap.dedent(text))
    return f


def test_check_of_a_good_file_exits_zero_and_reports_start_and_goal_after_the_changes(tmp_path, capsys):
    f = _write(tmp_path, GOOD)
    assert main(["check", str(f)]) == 0
    out = capsys.readouterr().out.splitlines()
    header = out[0].split("  ")
    assert [h.strip() for h in header if h.strip()] == CHECK_HEADER
    row = dict(zip(CHECK_HEADER, (c.strip() for c in out[2].split("  ") if c.strip())))
    assert row["changes"] == "3" and row["start after"] == "valid" and row["goal after"] == "valid"


def test_check_columns_are_aligned_under_their_headers(capsys):
    assert main(["check"]) == 0
    lines = [line for line in capsys.readouterr().out.splitlines() if line.strip()]
    header, rule, rows = lines[0], lines[1], lines[2:]
    spans = [(i, i + len(dash)) for i, dash in _dashes(rule)]
    assert len(spans) == len(CHECK_HEADER)
    for line in [header, *rows]:
        for lo, hi in spans:
            assert line[lo - 1 : lo] in ("", " ") and line[hi : hi + 1] in ("", " "), (
                f"a cell crosses a column: {line!r}"
            )
        assert "INVALIDvalid" not in line and "validvalid" not in line


def _dashes(rule: str) -> list[tuple[int, str]]:
    out, i = [], 0
    for part in rule.split(" "):
        if part:
            out.append((i, part))
        i += len(part) + 1
    return out


def test_check_exits_non_zero_naming_the_file_and_key_of_a_lock_of_an_unknown_joint(tmp_path, capsys):
    f = _write(tmp_path, GOOD.replace("{joint: joint3, value: 0.0}", "{joint: elbow, value: 0.0}"))
    assert main(["check", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}: changes[0].lock_joint.joint: unknown joint 'elbow'" in err and "joint1, joint2, joint3" in err


def test_check_exits_non_zero_on_a_move_of_an_unknown_obstacle(tmp_path, capsys):
    f = _write(tmp_path, GOOD.replace("{name: a, xyz", "{name: b, xyz"))
    assert main(["check", str(f)]) == 2
    assert f"{f}: changes[1].move_obstacle.name: unknown obstacle 'b'" in capsys.readouterr().err


def test_check_exits_non_zero_when_the_changes_make_the_goal_invalid(tmp_path, capsys):
    sc = load_scenario(str(_write(tmp_path, GOOD)))
    st = sc.setup()
    x, y, z = st.robot.link_positions(st.cspace.to_robot(st.goal[None]), st.robot.end_effector_link)[0]
    blocker = f"  - {{add_obstacle: {{name: on_goal, type: sphere, radius: 0.05, xyz: [{x}, {y}, {z}]}}}}\n"
    f = _write(tmp_path, GOOD + blocker)
    assert main(["check", str(f)]) == 1
    captured = capsys.readouterr()
    assert "goal is invalid after the changes" in captured.err and "on_goal" in captured.err
    row = [c.strip() for c in captured.out.splitlines()[2].split("  ") if c.strip()]
    assert dict(zip(CHECK_HEADER, row))["goal"] == "valid" and dict(zip(CHECK_HEADER, row))["goal after"] == "INVALID"


def test_an_unknown_joint_in_a_change_fails_before_any_roadmap_is_built(tmp_path, monkeypatch):
    from mpv_planner.bench.scenario_run import run_scenario
    from mpv_planner.planning.roadmap import Roadmap

    def no_roadmap(*args, **kwargs):
        raise AssertionError("a roadmap was built before the scenario was validated")

    monkeypatch.setattr(Roadmap, "build", no_roadmap)
    text = GOOD.replace("{joint: joint2, lower", "{joint: wrist, lower")
    f = _write(tmp_path, text)
    with pytest.raises(ScenarioError) as info:
        run_scenario(str(f))
    assert str(info.value).startswith(f"{f}: changes[2].limit_joint.joint: unknown joint 'wrist'")


@pytest.mark.parametrize(
    "old,new,expected",
    [
        ("value: 0.0}", 'value: "nan"}', "changes[0].lock_joint.value: must be a number, got 'nan' (str)"),
        ("value: 0.0}", "value: .nan}", "changes[0].lock_joint.value: must be finite"),
        ("lower: -1.0", "lower: true", "changes[2].limit_joint.lower: must be a number, got True (bool)"),
        ("xyz: [0.0, 1.2, 0.25]", 'xyz: "up"', "changes[1].move_obstacle.xyz: must be a list of 3 numbers"),
        ("xyz: [0.0, 1.2, 0.25]", "xyz: [0.0, 1.2]", "changes[1].move_obstacle.xyz: must have 3 values, got 2"),
        ("size: [0.1, 0.1, 0.5]", 'size: [0.1, "x", 0.5]', "obstacles[0].size[1]: must be a number, got 'x' (str)"),
        ("{name: a, type: box", "{name: 5, type: box", "obstacles[0].name: must be a non-empty string, got 5 (int)"),
        ("goal: {joint1: 1.0,", 'goal: {joint1: "1.0",', "goal.joint1: must be a number, got '1.0' (str)"),
    ],
    ids=["nan_string", "nan", "bool", "xyz_string", "xyz_short", "size_string", "name_int", "goal_string"],
)
def test_type_errors_name_the_file_the_key_path_and_the_expected_type(tmp_path, capsys, old, new, expected):
    assert old in GOOD
    f = _write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ScenarioError) as info:
        load_scenario(str(f)).setup()
    assert str(info.value).startswith(f"{f}: {expected}"), str(info.value)
    assert main(["check", str(f)]) == 2
    assert expected in capsys.readouterr().err
