"""The MotionBenchMaker suite: its bundled problems, rows and summary."""

import pytest

from mpv_planner.bench.motionbenchmaker import parse_sampler, problems, run_problem, summary
from mpv_planner.errors import MpvError


def test_every_bundled_family_has_its_scenes_with_their_requests():
    got = problems(["panda", "baxter"])
    fams = {(r, f) for r, f, _, _ in got}
    assert len(fams) == 10 and len(got) == 7 * 20 + 3 * 20
    assert all(req.name == scene.name.replace("scene", "request") for _, _, scene, req in got)
    assert len(problems(["panda"], per_family=2)) == 14


def test_an_unknown_robot_is_an_error_naming_the_valid_ones():
    with pytest.raises(MpvError, match="unknown MotionBenchMaker robot 'fetch'; valid robots: panda, baxter"):
        problems(["fetch"])


def _rows(robot: str = "panda", family: str = "box") -> list[dict]:
    base = dict(robot=robot, family=family, left_out=[], message="")
    return [
        {
            **base,
            "status": "ok",
            "rank_ok": True,
            "rank_s": 1.0,
            "recover_ok": True,
            "recover_valid": True,
            "recover_s": 0.01,
            "rrt_ok": True,
            "rrt_s": 0.5,
        },
        {
            **base,
            "status": "rank failed",
            "rank_ok": False,
            "rank_s": 10.0,
            "recover_ok": False,
            "recover_valid": False,
            "recover_s": None,
            "rrt_ok": False,
            "rrt_s": 10.0,
        },
        {
            **base,
            "status": "invalid",
            "rank_ok": False,
            "rank_s": None,
            "recover_ok": False,
            "recover_valid": False,
            "recover_s": None,
            "rrt_ok": False,
            "rrt_s": None,
        },
    ]


def test_summary_counts_only_problems_with_a_valid_start_and_goal():
    (s,) = summary(_rows())
    assert s["problems"] == 3 and s["valid_start_goal"] == 2
    assert s["rank_success"] == "1/2" and s["rank_s"] == "5.500 / 10.000"
    assert s["recover_success"] == "1/1" and s["rrt_success"] == "1/2"


def test_the_report_artefact_adds_a_row_per_robot_and_one_over_every_problem_under_the_run_stamp(tmp_path):
    from mpv_planner.bench.artefacts import read_artefact
    from mpv_planner.bench.motionbenchmaker import write_report
    from mpv_planner.bench.stamp import stamp

    rows = _rows("panda", "box") + _rows("panda", "cage") + _rows("baxter", "shelf")
    meta = stamp("mpv bench --suite motionbenchmaker")
    art = read_artefact("motionbenchmaker_report", directory=write_report(rows, meta, tmp_path).parent)
    assert art["stamp"] == meta  # the stamp of the run, not of the writing
    table = {r[0]: r for r in art["tables"]["main"]["rows"]}
    assert list(table) == ["baxter/shelf", "panda/box", "panda/cage", "baxter/all", "panda/all", "all"]
    assert table["panda/all"][1:4] == ["6", "4", "2/4"] and table["all"][1:4] == ["9", "6", "3/6"]


def test_parse_sampler_reads_name_weight_pairs():
    assert parse_sampler("uniform=0.5,bridge=0.5") == {"uniform": 0.5, "bridge": 0.5}
    with pytest.raises(MpvError, match="not name=weight"):
        parse_sampler("uniform")


@pytest.mark.slow
@pytest.mark.ci
def test_a_box_problem_is_ranked_recovered_validly_and_solved_by_rrtconnect():
    _, fam, scene, request = problems(["panda"], per_family=1)[3]
    assert fam == "box"
    row = run_problem("panda", fam, scene, request, 10.0, 1, {})
    assert row["status"] == "ok", row["message"]
    assert row["rank_ok"] and row["recover_ok"] and row["recover_valid"] and row["rrt_ok"]
    assert row["rrt_s"] <= 10.0
