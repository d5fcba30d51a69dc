"""Benchmark artefacts: the committed output files every figure in the docs comes from.

A benchmark writes its figures as an *artefact*, ``docs/results/<name>.json``: the stamp
(:func:`~mpv_planner.bench.stamp.stamp`: the command, the commit, the date, the CPU model
and the core count), one or more named tables (header, rows, a note), and optionally the
raw measurements. The docs never carry a figure by hand: a Markdown file holds a block

.. code-block:: text

    <!-- artefact: speed recovery -->
    <!-- /artefact -->

and ``mpv bench --render-docs`` fills it with that artefact's table and the line naming
the file and its stamp. ``mpv bench --check-docs`` (and a test) fails when a block is out
of date with its artefact, so a figure cannot drift from the output it came from.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mpv_planner.bench.stamp import stamp, stamp_line
from mpv_planner.errors import MpvError

CHECKOUT = Path(__file__).resolve().parents[2]
"""The checkout this module belongs to (its docs and artefacts)."""

RESULTS_DIR = CHECKOUT / "docs" / "results"
"""Where artefacts are committed."""

DOC_FILES = ("README.md", "docs/design.md", "docs/performance.md", "docs/results.md")
"""The Markdown files whose artefact blocks ``--render-docs`` fills (relative to the checkout)."""

_BLOCK = re.compile(
    r"(?P<open><!-- artefact: (?P<name>[A-Za-z0-9_.-]+(?:/[A-Za-z0-9_.-]+)*)(?: (?P<table>[A-Za-z0-9_.-]+))? -->\n)"
    r"(?P<body>.*?)"
    r"(?P<close><!-- /artefact -->)",
    re.S,
)


@dataclass(frozen=True)
class Table:
    """One table of an artefact, already formatted (every cell a string)."""

    header: Sequence[str]
    """Column titles."""
    rows: Sequence[Sequence[str]]
    """One list of cells per row, as long as the header."""
    note: str = ""
    """Markdown printed under the table (units, what a column means, fairness caveats)."""
    align: Sequence[str] = field(default_factory=tuple)
    """Per column ``l`` or ``r`` (default: first column left, the rest right)."""

    def __post_init__(self) -> None:
        for i, r in enumerate(self.rows):
            if len(r) != len(self.header):
                raise MpvError(f"artefact table row {i} has {len(r)} cells, the header {len(self.header)}")

    def as_dict(self) -> dict[str, Any]:
        """The JSON object of the table."""
        return {
            "header": list(self.header),
            "rows": [list(map(str, r)) for r in self.rows],
            "note": self.note,
            "align": list(self.align),
        }

    @staticmethod
    def from_dict(d: dict[str, Any]) -> Table:
        """The table of a JSON object written by :meth:`as_dict`."""
        return Table(d["header"], d["rows"], d.get("note", ""), d.get("align", ()))

    def markdown(self) -> str:
        """The table in Markdown, its note below it."""
        align = list(self.align) or ["l"] + ["r"] * (len(self.header) - 1)
        rule = ["---" if a == "l" else "---:" for a in align]
        lines = ["| " + " | ".join(self.header) + " |", "|" + "|".join(rule) + "|"]
        lines += ["| " + " | ".join(map(str, r)) + " |" for r in self.rows]
        if self.note:
            lines += ["", self.note]
        return "\n".join(lines)


def artefact_path(name: str, directory: Path | None = None) -> Path:
    """``docs/results/<name>.json`` (or under ``directory``); ``name`` may name a
    subdirectory (``motionbenchmaker/motionbenchmaker_report``)."""
    return (directory or RESULTS_DIR) / f"{name}.json"


def write_artefact(
    name: str,
    command: str,
    tables: dict[str, Table],
    data: Any = None,
    directory: Path | None = None,
    stamped: dict[str, Any] | None = None,
) -> Path:
    """Write the artefact ``name``: its stamp for ``command``, its tables and raw ``data``.

    Args:
        name: the artefact's name (its file is ``<directory>/<name>.json``).
        command: the command line that measured it.
        tables: its tables by name.
        data: raw measurements (JSON-serialisable).
        directory: where (default ``docs/results``).
        stamped: the stamp taken when the measurement began (its command must be
            ``command``); default: stamped now.

    Returns:
        The path written.
    """
    if stamped is not None and stamped.get("command") != command:
        raise MpvError(f"artefact {name!r}: its stamp is of `{stamped.get('command')}`, not of `{command}`")
    path = artefact_path(name, directory)
    path.parent.mkdir(parents=True, exist_ok=True)
    obj = {
        "stamp": dict(stamped) if stamped is not None else stamp(command),
        "tables": {k: t.as_dict() for k, t in tables.items()},
        "data": data,
    }
    path.write_text(json.dumps(obj, indent=1, sort_keys=False, default=float) + "\n")
    return path


def read_artefact(name: str, directory: Path | None = None) -> dict[str, Any]:
    """The JSON object of artefact ``name``.

    Raises:
        MpvError: no such file, or it is not an artefact (names the file).
    """
    path = artefact_path(name, directory)
    try:
        obj = json.loads(path.read_text())
    except FileNotFoundError as e:
        raise MpvError(f"artefact {name!r}: {path} does not exist (run the command that writes it)") from e
    except json.JSONDecodeError as e:
        raise MpvError(f"artefact {name!r}: {path} is not JSON ({e})") from e
    if not isinstance(obj, dict) or "stamp" not in obj or "tables" not in obj:
        raise MpvError(f"artefact {name!r}: {path} has no 'stamp' and 'tables'")
    return obj


def render_block(name: str, table: str | None, directory: Path | None = None) -> str:
    """The Markdown a block ``<!-- artefact: name table -->`` holds: the table (the only
    one when ``table`` is None) and the line naming its file and stamp."""
    obj = read_artefact(name, directory)
    tables = obj["tables"]
    if table is None:
        if len(tables) != 1:
            raise MpvError(f"artefact {name!r} has tables {sorted(tables)}: the block must name one")
        table = next(iter(tables))
    if table not in tables:
        raise MpvError(f"artefact {name!r} has no table {table!r}; it has {sorted(tables)}")
    body = Table.from_dict(tables[table]).markdown()
    src = f"From `docs/results/{name}.json`, written by {stamp_line(obj['stamp'])}."
    return f"{src}\n\n{body}\n"


def render_text(text: str, directory: Path | None = None) -> str:
    """``text`` with every artefact block filled from its artefact."""

    def fill(m: re.Match[str]) -> str:
        return m.group("open") + render_block(m.group("name"), m.group("table"), directory) + m.group("close")

    return _BLOCK.sub(fill, text)


def blocks(text: str) -> list[tuple[str, str | None]]:
    """The (artefact, table) of every block in ``text``."""
    return [(m.group("name"), m.group("table")) for m in _BLOCK.finditer(text)]


def stale_docs(files: Iterable[str] = DOC_FILES, root: Path = CHECKOUT) -> list[str]:
    """The files (relative to ``root``) whose artefact blocks differ from their artefacts."""
    out = []
    for rel in files:
        p = root / rel
        if p.exists() and render_text(p.read_text(), root / "docs" / "results") != p.read_text():
            out.append(rel)
    return out


def render_docs(files: Iterable[str] = DOC_FILES, root: Path = CHECKOUT) -> list[str]:
    """Fill every artefact block of ``files`` in place; returns the files changed."""
    changed = []
    for rel in files:
        p = root / rel
        if not p.exists():
            continue
        old = p.read_text()
        new = render_text(old, root / "docs" / "results")
        if new != old:
            p.write_text(new)
            changed.append(rel)
    return changed


def tables_from_markdown(text: str) -> list[Table]:
    """The Markdown tables of a benchmark's report, in order (each with the paragraph after it as its note)."""
    lines = text.splitlines()
    out: list[Table] = []
    i = 0
    while i < len(lines):
        if lines[i].startswith("|") and i + 1 < len(lines) and set(lines[i + 1].replace("|", "").strip()) <= set("-: "):

            def cells(line: str) -> list[str]:
                return [c.strip() for c in line.strip().strip("|").split("|")]

            header = cells(lines[i])
            align = ["r" if c.strip().endswith(":") else "l" for c in lines[i + 1].strip().strip("|").split("|")]
            rows = []
            i += 2
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(cells(lines[i]))
                i += 1
            note: list[str] = []
            j = i + 1 if i < len(lines) and not lines[i].strip() else i
            while j < len(lines) and lines[j].strip() and not lines[j].startswith(("|", "#")):
                note.append(lines[j])
                j += 1
            out.append(Table(header, rows, " ".join(note), align))
            i = j
        else:
            i += 1
    return out


def write_report_artefact(name: str, command: str, markdown: str, directory: Path | None = None) -> Path:
    """The artefact of a benchmark report written as Markdown: its tables, named
    ``table1``, ``table2``, ... in order (the first also ``main``), and the report itself."""
    tables = tables_from_markdown(markdown)
    if not tables:
        raise MpvError(f"artefact {name!r}: the report of `{command}` holds no table")
    named = {"main": tables[0], **{f"table{k + 1}": t for k, t in enumerate(tables)}}
    return write_artefact(name, command, named, data={"report": markdown}, directory=directory)
