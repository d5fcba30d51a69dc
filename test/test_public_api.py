import importlib

import mpv_planner

INTERNALS = {
    "ObstacleTable": "mpv_planner.collision.obstacles",
    "AllowedCollisions": "mpv_planner.collision.acm",
    "find_package": "mpv_planner.model.uris",
    "resolve_uri": "mpv_planner.model.uris",
    "MessageError": "mpv_planner.errors",
    "PlanningError": "mpv_planner.errors",
    "ScenarioError": "mpv_planner.errors",
    "SettingsError": "mpv_planner.model.settings",
    "hausdorff": "mpv_planner.planning.metrics",
    "random_shortcut": "mpv_planner.planning.recovery",
    "Deadline": "mpv_planner.planning.recovery",
}


def test_every_public_name_is_importable_from_the_package():
    for name in mpv_planner.__all__:
        assert getattr(mpv_planner, name) is not None, name


def test_the_public_api_is_the_small_core():
    assert len(mpv_planner.__all__) <= 35
    for core in ("MPVPlanner", "PlannerSettings", "RecoverySettings", "LockJoint", "MpvError", "load_scenario"):
        assert core in mpv_planner.__all__


def test_internals_are_not_exported_but_import_from_their_subpackage():
    for name, module in INTERNALS.items():
        assert name not in mpv_planner.__all__, name
        assert hasattr(importlib.import_module(module), name), (name, module)


def test_the_only_error_exported_is_the_root():
    errors = [n for n in mpv_planner.__all__ if isinstance(getattr(mpv_planner, n), type) and n.endswith("Error")]
    assert errors == ["MpvError"]
