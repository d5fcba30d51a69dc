"""Artefacts: figures in the docs are filled from committed benchmark outputs."""

from __future__ import annotations

import json

import pytest

from mpv_planner.bench import artefacts as A
from mpv_planner.errors import MpvError


def _write(tmp_path, name="speed", rows=(("cluttered", "1.0 ms"),)):
    return A.write_artefact(
        name,
        "mpv bench --speed",
        {"recovery": A.Table(["scenario", "time"], [list(r) for r in rows], note="median of 3 seeds")},
        data={"raw": [1.0]},
        directory=tmp_path,
    )


def test_an_artefact_records_the_command_commit_date_and_cpu(tmp_path):
    obj = json.loads(_write(tmp_path).read_text())
    assert set(obj["stamp"]) == {"command", "commit", "date", "cpu", "cores"}
    assert obj["stamp"]["command"] == "mpv bench --speed"
    assert obj["stamp"]["cores"] >= 1
    assert obj["data"] == {"raw": [1.0]}


def test_a_block_is_filled_with_its_table_and_the_line_naming_its_file(tmp_path):
    _write(tmp_path, rows=(("cluttered", "1.5 ms"), ("pick_and_place", "2.5 ms")))
    text = "before\n<!-- artefact: speed recovery -->\nstale\n<!-- /artefact -->\nafter\n"
    out = A.render_text(text, tmp_path)
    assert "stale" not in out
    assert "| cluttered | 1.5 ms |" in out and "| pick_and_place | 2.5 ms |" in out
    assert "`docs/results/speed.json`" in out and "`mpv bench --speed`" in out
    assert out.startswith("before\n") and out.endswith("<!-- /artefact -->\nafter\n")
    assert A.render_text(out, tmp_path) == out  # filling is idempotent


def test_a_block_naming_a_missing_table_is_refused_with_the_tables_it_has(tmp_path):
    _write(tmp_path)
    with pytest.raises(MpvError, match=r"no table 'other'.*\['recovery'\]"):
        A.render_text("<!-- artefact: speed other -->\n<!-- /artefact -->", tmp_path)


def test_a_missing_artefact_is_refused_naming_its_file(tmp_path):
    with pytest.raises(MpvError, match=r"nothing\.json does not exist"):
        A.read_artefact("nothing", tmp_path)


def test_a_row_of_the_wrong_length_is_refused():
    with pytest.raises(MpvError, match="row 0 has 1 cells, the header 2"):
        A.Table(["a", "b"], [["x"]])


def test_the_committed_docs_match_their_artefacts():
    assert A.stale_docs() == []


def test_a_reports_tables_become_an_artefact_with_their_notes(tmp_path):
    report = "# Speed\n\nintro\n\n| scenario | ms |\n| :--- | ---: |\n| cluttered | 1.5 |\n\nmedian of 3 seeds\n"
    A.write_report_artefact("speed", "mpv bench --speed", report, tmp_path)
    block = A.render_text("<!-- artefact: speed main -->\n<!-- /artefact -->", tmp_path)
    assert "| cluttered | 1.5 |" in block and "median of 3 seeds" in block
    assert "|---|---:|" in block


def test_a_report_without_a_table_is_refused(tmp_path):
    with pytest.raises(MpvError, match="holds no table"):
        A.write_report_artefact("speed", "mpv bench --speed", "# nothing here\n", tmp_path)


def test_a_stamp_is_dirty_for_edited_code_but_not_for_the_outputs_a_benchmark_writes(tmp_path):
    import subprocess

    from mpv_planner.bench.stamp import OUTPUTS, _commit

    def git(*args: str) -> None:
        subprocess.run(["git", "-C", str(tmp_path), *args], check=True, capture_output=True)

    git("init", "-q")
    (tmp_path / OUTPUTS).mkdir(parents=True)
    (tmp_path / OUTPUTS / "runs.csv").write_text("a\n")
    (tmp_path / "code.py").write_text("x = 1\n")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "c")
    clean = _commit(tmp_path)
    assert len(clean) == 12 and not clean.endswith("-dirty")
    (tmp_path / OUTPUTS / "runs.csv").write_text("b\n")  # a benchmark rewrote its output
    assert _commit(tmp_path) == clean
    (tmp_path / "code.py").write_text("x = 2\n")
    assert _commit(tmp_path) == clean + "-dirty"


def test_an_artefact_keeps_the_stamp_its_run_took_and_refuses_one_of_another_command(tmp_path):
    from mpv_planner.bench.artefacts import Table, read_artefact, write_artefact
    from mpv_planner.bench.stamp import stamp
    from mpv_planner.errors import MpvError

    began = {**stamp("mpv bench --x"), "date": "2000-01-01 00:00 UTC"}
    t = {"main": Table(["a"], [["1"]])}
    write_artefact("x", "mpv bench --x", t, directory=tmp_path, stamped=began)
    assert read_artefact("x", tmp_path)["stamp"] == began
    with pytest.raises(MpvError, match="mpv bench --y"):
        write_artefact("x", "mpv bench --y", t, directory=tmp_path, stamped=began)
