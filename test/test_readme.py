"""The README's Python example runs as written and recovers a valid path."""

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_example_recovers_a_valid_path_after_its_changes():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert len(blocks) == 1, "the README has one Python example"
    scope: dict = {}
    exec(compile(blocks[0], str(README), "exec"), scope)
    result, planner = scope["result"], scope["planner"]
    assert result.success, result.reason
    assert planner.cspace.locked == {"joint3": 0.0}
    assert "post" in planner.world
    assert planner.checker.path_valid(result.path)
