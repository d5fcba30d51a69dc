"""The stamp every committed benchmark output carries: command, commit, date, CPU."""

from __future__ import annotations

import datetime as _dt
import os
import platform
import subprocess
from pathlib import Path
from typing import Any


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


OUTPUTS = "docs/results"
"""Where benchmarks write their committed outputs (relative to the checkout): changes there
do not make a stamp dirty, since a benchmark writing into it changes it before it stamps."""


def _git(here: Path, *args: str) -> str | None:
    try:
        out = subprocess.run(["git", "-C", str(here), *args], capture_output=True, text=True, timeout=10, check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if out.returncode == 0 else None


def _commit(here: Path | None = None) -> str:
    """The commit of the checkout at ``here`` (default: this package's) as 12 hex digits,
    ``-dirty`` when tracked files outside :data:`OUTPUTS` differ from it."""
    here = here or Path(__file__).resolve().parents[2]
    head = _git(here, "rev-parse", "--short=12", "HEAD")
    if not head:
        return "unknown"
    changed = _git(here, "status", "--porcelain", "--untracked-files=no", "--", ".", f":(exclude){OUTPUTS}")
    return head + ("-dirty" if changed else "")


def stamp(command: str) -> dict[str, Any]:
    """Where a figure came from: the command, the commit (``-dirty`` with local edits to
    anything but the committed outputs), the UTC date, the CPU model and the number of cores."""
    return {
        "command": command,
        "commit": _commit(),
        "date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "cpu": _cpu_model(),
        "cores": os.cpu_count() or 1,
    }


def stamp_line(s: dict[str, Any]) -> str:
    """The stamp as one Markdown line, for generated tables."""
    return f"`{s['command']}` at {s['commit']}, {s['date']}, {s['cpu']} ({s['cores']} cores)"
