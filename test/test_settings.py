import pytest

from mpv_planner.model.settings import PlannerSettings, SettingsError


def test_settings_reject_bad_values_naming_them():
    with pytest.raises(SettingsError, match="samples"):
        PlannerSettings(samples=0)
    with pytest.raises(SettingsError, match="RRTConnect"):
        PlannerSettings(fallback_planner="Dijkstra")
    with pytest.raises(SettingsError, match="resolution"):
        PlannerSettings(resolution=float("nan"))


def test_every_accepted_fallback_planner_exists_in_the_ompl_bindings():
    from mpv_planner.model.settings import FALLBACK_PLANNERS
    from mpv_planner.ompl.bridge import PLANNERS

    assert set(FALLBACK_PLANNERS) <= set(PLANNERS)


def test_from_dict_names_an_unknown_key_and_where_it_came_from():
    with pytest.raises(SettingsError, match="my.yaml.*'samplez'"):
        PlannerSettings.from_dict({"samplez": 3}, where="my.yaml")


def test_replace_validates_and_keeps_other_fields():
    s = PlannerSettings(seed=3).replace(samples=10)
    assert (s.seed, s.samples) == (3, 10)
    with pytest.raises(SettingsError):
        s.replace(k=0)
