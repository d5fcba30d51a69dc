"""The node tools' artefacts: the soak's table and the cold start's, judged against their
targets, from given measurements (no ROS process: the real runs are ``mpv soak --out`` and
``python -m mpv_planner.ros_tools.cold_start --out``)."""

from __future__ import annotations

import math

from mpv_planner.bench import artefacts as A
from mpv_planner.ros_tools.cold_start import COLD_START_TARGET_S, StartTime, write_cold_start_report
from mpv_planner.ros_tools.soak_report import HEADER, NODE_TARGETS, SoakReport, soak_table, write_soak_report

SETTINGS = {"scenario": "cluttered", "samples": 500, "rate_hz": 100.0, "flap_hz": 50.0, "query_period_s": 0.1}


def _burst(query: list[float], **extra) -> dict:
    return {
        "messages": 500,
        "send_s": 5.0,
        "caught_up": True,
        "catch_up_s": 0.04,
        "query": query,
        "receipt_to_applied": [0.002, 0.003, 0.010],
        "applied_at_catch_up_s": 0.002,
        "apply_parts_at_catch_up": {},
        "rss_mib": 400.0,
        **extra,
    }


def _qos(latencies: list[float], messages: int = 4, once: bool = True) -> dict:
    return {
        "messages": messages,
        "send_to_trajectory": latencies,
        "applied_once": once,
        "trajectories": len(latencies),
        "caught_up": len(latencies) == messages,
        "rss_mib": 400.0,
    }


def _report(**phases) -> SoakReport:
    base = {
        "moves": _burst([0.010, 0.020, 0.140]),
        "qos_latched": _qos([0.010, 0.011, 0.012, 0.013]),
        "qos_volatile": _qos([0.0105, 0.0115, 0.0125, 0.0135]),
        "adds#1": _burst([0.010, 0.200], all_in_world=True, rss_mib=401.0),
        "markers": {
            "markers": 10_000,
            "rounds": 3,
            "receipt_to_applied": [0.30, 0.35, 0.40],
            "publish_to_applied": [0.40, 0.45, 0.70],
            "apply_parts": [{}, {}, {}],
            "query": [0.05, 0.06, 0.07],
            "obstacles_at_query": 10_009,
            "delete_receipt_to_applied": [0.1, 0.1, 0.1],
            "delete_to_trajectory": [0.2, math.nan, 0.3],
            "caught_up": False,
            "rss_mib": 420.0,
        },
        "flapping": _burst([0.5, 0.6]),
        "restart": {"caught_up": True, "start_to_first_valid_s": 7.5, "from_cache": True, "rss_mib": 380.0},
    }
    base.update(phases)
    return SoakReport(base, trajectories=120, invalid=[], apply_ms={"median": 0.4, "max": 1.2, "obstacles": 1000.0})


def _row(table: A.Table, phase: str, starts: str) -> list[str]:
    found = [list(r) for r in table.rows if r[0] == phase and r[1].startswith(starts)]
    assert len(found) == 1, (phase, starts, table.rows)
    return found[0]


def test_the_soak_artefact_is_stamped_and_renders_its_table_in_a_docs_block(tmp_path):
    path = write_soak_report(_report(), SETTINGS, "mpv soak --out docs/results", tmp_path)
    obj = A.read_artefact("soak_report", tmp_path)
    assert path.name == "soak_report.json"
    assert obj["stamp"]["command"] == "mpv soak --out docs/results" and obj["stamp"]["cores"] >= 1
    assert obj["data"]["targets_s"] == NODE_TARGETS
    assert obj["data"]["report"]["phases"]["markers"]["obstacles_at_query"] == 10_009
    block = A.render_text("<!-- artefact: soak_report phases -->\n<!-- /artefact -->", tmp_path)
    assert "`docs/results/soak_report.json`" in block and "| " + " | ".join(HEADER) + " |" in block


def test_each_targeted_soak_figure_is_marked_ok_or_miss_on_its_median_and_worst():
    t = soak_table(_report(), SETTINGS)
    # a 10,000-marker message: applied within 0.5 s after receipt, not always after publishing
    assert _row(t, "markers", "10,000-marker message: receipt")[3:] == ["350.0 ms ok", "400.0 ms ok", "≤ 500 ms"]
    assert _row(t, "markers", "10,000-marker message: published")[3:5] == ["450.0 ms ok", "700.0 ms MISS"]
    assert _row(t, "markers", "`~/query` answer with 10,009 obstacles")[3:] == ["60.0 ms ok", "70.0 ms ok", "≤ 100 ms"]
    # a deletion that never reached a trajectory misses the target whatever the others did
    assert _row(t, "markers", "10,000 deletes in one message: published")[3:5] == ["250.0 ms ok", "1 timed out MISS"]
    # the longest ~/query of a 100 Hz burst
    assert _row(t, "moves", "`~/query`")[4] == "140.0 ms ok"
    assert _row(t, "adds#1", "`~/query`")[4] == "200.0 ms MISS"


def test_a_burst_slower_than_100_hz_is_not_judged_by_the_burst_query_target():
    row = _row(soak_table(_report(), SETTINGS), "flapping", "`~/query`")
    assert row[3:] == ["550.0 ms", "600.0 ms", "—"]


def test_the_qos_rows_compare_trajectory_counts_and_the_difference_of_the_medians():
    t = soak_table(_report(), SETTINGS)
    assert _row(t, "qos", "messages that reached a trajectory")[3] == "4/4 / 4/4 ok"
    assert _row(t, "qos", "median sent")[3] == "+0.50 ms ok"
    slow = _report(qos_volatile=_qos([0.013, 0.014, 0.015]))  # one message lost, medians 2 ms apart
    t = soak_table(slow, SETTINGS)
    assert _row(t, "qos", "messages that reached a trajectory")[3] == "4/4 / 3/4 MISS"
    assert _row(t, "qos", "median sent")[3] == "+2.50 ms MISS"


def test_an_invalid_trajectory_makes_the_check_row_a_miss():
    r = _report()
    r.invalid.append("invalid in the world sent (state 3: ...)")
    assert _row(soak_table(r, SETTINGS), "all", "published")[3] == "120 checked, 1 invalid MISS"


def test_the_cold_start_artefact_says_whether_the_cache_was_cold_and_judges_the_target(tmp_path):
    starts = [
        StartTime(183.4, ("broad_phase", "check_batch"), "/tmp/numba"),
        StartTime(6.25, (), "/tmp/numba"),
        StartTime(math.nan, (), "/tmp/numba"),
    ]
    write_cold_start_report(starts, "python -m mpv_planner.ros_tools.cold_start --cold", tmp_path)
    obj = A.read_artefact("cold_start_report", tmp_path)
    assert obj["stamp"]["command"] == "python -m mpv_planner.ros_tools.cold_start --cold"
    assert obj["data"]["target_s"] == COLD_START_TARGET_S
    assert obj["data"]["starts"][0]["cold_kernels"] == ["broad_phase", "check_batch"]
    rows = A.Table.from_dict(obj["tables"]["starts"]).rows
    assert rows[0] == ["cold", "cold: 2 kernels compiled", "183.4 s MISS", "≤ 45 s"]
    assert rows[1] == ["warm", "warm: every kernel cached", "6.2 s ok", "≤ 45 s"]
    assert rows[2][2] == "did not come up MISS"
    block = A.render_text("<!-- artefact: cold_start_report -->\n<!-- /artefact -->", tmp_path)
    assert "| cold | cold: 2 kernels compiled | 183.4 s MISS | ≤ 45 s |" in block
