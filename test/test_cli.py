import json
import subprocess
import sys

from mpv_planner.cli.commands import main


def test_check_prints_every_scenario_with_valid_endpoints_and_an_invalid_straight_motion(capsys):
    assert main(["check"]) == 0
    out = capsys.readouterr().out.splitlines()
    rows = [line for line in out[2:] if line.strip()]  # under the header and its rule
    assert [r.split()[0] for r in rows] == ["cluttered", "pick_and_place", "object_displacement"]
    for r in rows:
        cells = r.split()
        assert cells[4:7] == ["valid", "valid", "INVALID"], r


def test_recover_json_prints_exactly_one_design_object(capsys):
    assert main(["recover", "--scenario", "cluttered", "--json", "--seed", "2"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1
    data = json.loads(out[0])
    assert data["scenario"] == "cluttered" and data["method"] in ("kept", "local", "ranked", "repaired", "fallback")
    assert data["joint_names"] == ["joint1", "joint2"] and data["locked"] == {"joint3": 0.0}
    assert data["trajectory_duration_s"] > 0.0 and 2 <= data["trajectory_vertices"] <= data["nodes"]


def test_unknown_scenario_is_a_clear_error_with_exit_status_2(capsys):
    assert main(["recover", "--scenario", "nope"]) == 2
    err = capsys.readouterr().err
    assert "unknown scenario 'nope'" in err and "cluttered" in err


def test_the_core_library_imports_without_rclpy():
    code = (
        "import sys, importlib, pkgutil\n"
        "import mpv_planner\n"
        "mods = [m.name for m in pkgutil.walk_packages(mpv_planner.__path__, 'mpv_planner.')\n"
        "        if not m.name.startswith('mpv_planner.ros')]\n"
        "assert len(mods) > 30, mods\n"
        "for m in mods: importlib.import_module(m)\n"
        "bad = [m for m in sys.modules if m.startswith(('rclpy', 'visualization_msgs', 'std_msgs'))]\n"
        "print(bad)\n"
        "assert not bad, bad\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr


def test_demo_prints_the_execution_time_and_vertices_of_the_recovered_trajectory(capsys, tmp_path):
    import re

    from mpv_planner.bench.scenario_run import recovered_trajectory, run_scenario

    assert main(["demo", "cluttered", "--seed", "2", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out.splitlines()
    tr = recovered_trajectory(run_scenario("cluttered", seed=2))
    assert tr is not None
    line = next(s for s in out if s.startswith("[cluttered] ") and "recovery" in s)
    said = re.search(r"trajectory (\d+\.\d+) s through (\d+) vertices", line)
    assert said and (said.group(1), int(said.group(2))) == (f"{tr.duration:.2f}", tr.vertices), line
    header = next(i for i, s in enumerate(out) if s.startswith("scenario "))
    assert out[header].split()[-3:] == ["execution", "[s]", "vertices"]
    row = out[header + 2].split()
    assert row[0] == "cluttered" and row[-2:] == [f"{tr.duration:.2f}", str(tr.vertices)]
