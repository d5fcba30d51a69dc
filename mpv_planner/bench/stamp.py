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


def _commit() -> str:
    here = Path(__file__).resolve().parents[2]
    try:
        out = subprocess.run(
            ["git", "-C", str(here), "describe", "--always", "--dirty", "--abbrev=12"],
            capture_output=True,
            text=True,
            timeout=10,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() or "unknown"


def stamp(command: str) -> dict[str, Any]:
    """Where a figure came from: the command, the commit (``-dirty`` with local edits),
    the UTC date, the CPU model and the number of cores."""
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
