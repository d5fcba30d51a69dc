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


def test_sampler_mix_reads_a_yaml_mapping_in_sampler_order():
    s = PlannerSettings.from_dict({"sampler": {"bridge": 0.2, "uniform": 0.5, "gaussian": 0.2, "obstacle": 0.1}})
    assert s.sampler == (("uniform", 0.5), ("gaussian", 0.2), ("bridge", 0.2), ("obstacle", 0.1))
    assert s.as_dict()["sampler"] == {"uniform": 0.5, "gaussian": 0.2, "bridge": 0.2, "obstacle": 0.1}
    assert s.replace(seed=3).sampler == s.sampler
    assert PlannerSettings().sampler == (("uniform", 1.0),)


@pytest.mark.parametrize(
    "changes,match",
    [
        ({"sampler": {"halton": 1.0}}, "unknown sampler 'halton'; valid samplers: uniform, gaussian, bridge, obstacle"),
        ({"sampler": {"uniform": -1.0}}, "weight of 'uniform' must be a finite number >= 0, got -1.0"),
        ({"sampler": {"uniform": 0, "bridge": 0}}, "weights must not all be zero"),
        ({"sampler": "uniform"}, "sampler must be a mapping"),
        ({"rank_time_limit": 0.0}, "rank_time_limit must be a positive number"),
        ({"sampler_sigma": -0.1}, "sampler_sigma must be a positive number"),
        ({"path_samples": -1}, "path_samples must be a non-negative integer"),
        ({"path_samples": 2.5}, "path_samples must be a non-negative integer"),
    ],
)
def test_new_ranking_settings_reject_bad_values_naming_them(changes, match):
    with pytest.raises(SettingsError, match=match):
        PlannerSettings.from_dict(changes, where="scenario.yaml: key 'planner'")


def test_rank_time_limit_accepts_an_integer_as_seconds():
    assert PlannerSettings.from_dict({"rank_time_limit": 3}).rank_time_limit == 3.0
