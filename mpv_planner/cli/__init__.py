"""The ``mpv`` command: check, demo, recover, bench."""

from mpv_planner.cli.commands import main

__all__ = ["main"]
