from dataclasses import fields

import pytest

from mpv_planner.errors import MpvError
from mpv_planner.model.settings import FLAT_KEYS, GROUPS, PlannerSettings, SettingsError

# one bad value per settings field: (group, field, bad value); the group None is PlannerSettings itself
BAD = [
    (None, "seed", -1),
    ("roadmap", "samples", 0),
    ("roadmap", "neighbours", 0),
    ("roadmap", "sampler", "uniform"),
    ("roadmap", "sampler_sigma", 0.0),
    ("ranking", "max_paths", 0),
    ("ranking", "frechet_threshold", -0.1),
    ("ranking", "clearance_scale", float("inf")),
    ("ranking", "density_radius", 0.0),
    ("ranking", "persistence", -1.0),
    ("ranking", "time_limit", 0.0),
    ("ranking", "path_samples", -1),
    ("ranking", "shorten", "on"),
    ("ranking", "shorten_time", 0.0),
    ("ranking", "shorten_metric", "fast"),
    ("recovery", "connect_neighbours", 0),
    ("recovery", "detour_penalty", -2.0),
    ("recovery", "cost_bound", 0.9),
    ("recovery", "time_limit", 0.0),
    ("recovery", "bends", "yes"),
    ("recovery", "planned_detours", 1),
    ("recovery", "shorten", "yes"),
    ("recovery", "shortcut", 1),
    ("recovery", "shortcut_time", 0.0),
    ("recovery", "incremental", "yes"),
    ("fallback", "planner", "Dijkstra"),
    ("fallback", "time_limit", -5.0),
    ("fallback", "range", 0.0),
    ("fallback", "seeded", "no"),
    ("collision", "resolution", float("nan")),
    ("collision", "self_collision", "true"),
    ("collision", "allowed_samples", 0),
    ("collision", "threads", -1),
    ("collision", "joint_cells", None),
    ("collision", "mesh_model", "voxels"),
    ("collision", "lanes", 65),
    ("collision", "padding", 2.0),
    ("collision", "motion_check", "exact"),
    ("collision", "gate", "proven"),
]


def test_every_settings_field_has_a_bad_value_case():
    covered = {(g, f) for g, f, _ in BAD}
    expected = {(None, "seed")} | {(g, f.name) for g, cls in GROUPS.items() for f in fields(cls)}
    assert covered == expected


@pytest.mark.parametrize(("group", "name", "value"), BAD, ids=[f"{g}.{n}" if g else n for g, n, _ in BAD])
def test_a_bad_value_is_refused_with_a_message_naming_its_key(group, name, value):
    data = {name: value} if group is None else {group: {name: value}}
    with pytest.raises(SettingsError) as e:
        PlannerSettings.from_dict(data, where="my.yaml: key 'planner'")
    msg = str(e.value)
    assert "my.yaml" in msg and name in msg and repr(value) in msg


@pytest.mark.parametrize("old", sorted(FLAT_KEYS))
def test_a_flat_key_is_refused_naming_the_file_and_its_grouped_key(old):
    with pytest.raises(SettingsError) as e:
        PlannerSettings.from_dict({old: 1}, where="config/x.yaml: key 'planner'")
    msg = str(e.value)
    assert "config/x.yaml" in msg and repr(old) in msg and repr(FLAT_KEYS[old]) in msg


def test_every_flat_key_names_an_existing_grouped_field():
    for new in FLAT_KEYS.values():
        group, name = new.split(".")
        assert name in {f.name for f in fields(GROUPS[group])}


def test_every_accepted_fallback_planner_exists_in_the_ompl_bindings():
    from mpv_planner.model.settings import FALLBACK_PLANNERS
    from mpv_planner.ompl.bridge import PLANNERS

    assert set(FALLBACK_PLANNERS) <= set(PLANNERS)


def test_from_dict_names_an_unknown_key_and_where_it_came_from():
    with pytest.raises(SettingsError, match="my.yaml.*'samplez'"):
        PlannerSettings.from_dict({"roadmap": {"samplez": 3}}, where="my.yaml")
    with pytest.raises(SettingsError, match="my.yaml.*'roadmaps'"):
        PlannerSettings.from_dict({"roadmaps": {}}, where="my.yaml")


def test_a_group_that_is_not_a_mapping_is_refused():
    with pytest.raises(SettingsError, match="roadmap"):
        PlannerSettings.from_dict({"roadmap": 800})


def test_whole_numbers_are_read_as_floats_where_a_float_is_asked_for():
    s = PlannerSettings.from_dict({"fallback": {"time_limit": 2, "range": 1}, "collision": {"resolution": 1}})
    assert isinstance(s.fallback.time_limit, float) and isinstance(s.fallback.range, float)
    assert isinstance(s.collision.resolution, float)


def test_none_means_derived_and_is_the_default_of_the_derived_fields():
    s = PlannerSettings()
    assert s.ranking.frechet_threshold is None and s.ranking.density_radius is None
    assert s.recovery.time_limit is None and s.fallback.range is None
    assert PlannerSettings.from_dict({"ranking": {"frechet_threshold": None}}).ranking.frechet_threshold is None


def test_replace_validates_and_keeps_other_fields():
    s = PlannerSettings(seed=3).replace(roadmap={"samples": 10})
    assert (s.seed, s.roadmap.samples, s.roadmap.neighbours) == (3, 10, 5)
    with pytest.raises(SettingsError, match="neighbours"):
        s.replace(roadmap={"neighbours": 0})


def test_as_dict_round_trips_through_from_dict():
    s = PlannerSettings.from_dict({"seed": 4, "ranking": {"max_paths": 7}, "fallback": {"seeded": True}})
    assert PlannerSettings.from_dict(s.as_dict()) == s


def test_settings_errors_are_mpv_errors():
    assert issubclass(SettingsError, MpvError)


def test_sampler_mix_reads_a_yaml_mapping_in_sampler_order():
    s = PlannerSettings.from_dict(
        {"roadmap": {"sampler": {"bridge": 0.2, "uniform": 0.5, "gaussian": 0.2, "obstacle": 0.1}}}
    )
    assert s.roadmap.sampler == (("uniform", 0.5), ("gaussian", 0.2), ("bridge", 0.2), ("obstacle", 0.1))
    assert s.as_dict()["roadmap"]["sampler"] == {"uniform": 0.5, "gaussian": 0.2, "bridge": 0.2, "obstacle": 0.1}
    assert s.replace(seed=3).roadmap.sampler == s.roadmap.sampler
    assert PlannerSettings.from_dict(s.as_dict()) == s
    assert PlannerSettings().roadmap.sampler == (("uniform", 1.0),)


@pytest.mark.parametrize(
    "mix,match",
    [
        ({"halton": 1.0}, "unknown sampler 'halton'; valid samplers: uniform, gaussian, bridge, obstacle"),
        ({"uniform": -1.0}, "weight of 'uniform' must be a finite number >= 0, got -1.0"),
        ({"uniform": 0, "bridge": 0}, "weights must not all be zero"),
        ("uniform", "sampler must be a mapping"),
    ],
)
def test_a_bad_sampler_mix_is_refused_naming_the_sampler_key(mix, match):
    with pytest.raises(SettingsError, match=match) as e:
        PlannerSettings.from_dict({"roadmap": {"sampler": mix}}, where="scenario.yaml: key 'planner'")
    assert "scenario.yaml: key 'planner': roadmap.sampler" in str(e.value)


def test_path_samples_must_be_a_whole_number():
    with pytest.raises(SettingsError, match="path_samples must be an integer >= 0, got 2.5"):
        PlannerSettings.from_dict({"ranking": {"path_samples": 2.5}})


def test_ranking_time_limit_accepts_an_integer_as_seconds():
    assert PlannerSettings.from_dict({"ranking": {"time_limit": 3}}).ranking.time_limit == 3.0


@pytest.mark.parametrize("gone", [{"growth_steps": 3}, {"roadmap": {"growth_steps": 3}}])
def test_growth_steps_is_refused_naming_the_ranking_time_limit(gone):
    with pytest.raises(SettingsError) as e:
        PlannerSettings.from_dict(gone, where="config/x.yaml: key 'planner'")
    msg = str(e.value)
    assert "config/x.yaml" in msg and "growth_steps" in msg and "'ranking.time_limit'" in msg


# ---------------------------------------------------------------------------- TrajectorySettings
# per field: a valid value other than the default, and a bad one
TRAJECTORY = {"max_deviation": (0.0, -0.01), "velocity_scaling": (0.25, 1.01), "acceleration_limit": (0.5, 0.0)}


def test_every_trajectory_field_has_a_case():
    from mpv_planner.model.trajectory_settings import TrajectorySettings

    assert set(TRAJECTORY) == {f.name for f in fields(TrajectorySettings)}


@pytest.mark.parametrize("name", sorted(TRAJECTORY))
def test_a_valid_trajectory_value_is_taken_from_a_mapping(name):
    from mpv_planner.model.trajectory_settings import TrajectorySettings

    good = TRAJECTORY[name][0]
    assert getattr(TrajectorySettings.from_mapping({name: good}), name) == good


@pytest.mark.parametrize("name", sorted(TRAJECTORY))
def test_a_bad_trajectory_value_is_refused_naming_where_the_field_and_its_range(name):
    from mpv_planner.model.trajectory_settings import RANGES, TrajectorySettings

    bad = TRAJECTORY[name][1]
    with pytest.raises(MpvError) as e:
        TrajectorySettings.from_mapping({name: bad}, where="x.yaml: key 'trajectory'")
    msg = str(e.value)
    assert msg.startswith("x.yaml: key 'trajectory': ") and name in msg and RANGES[name] in msg and repr(bad) in msg


@pytest.mark.parametrize("key", ["trajectory", "max_deviation", "velocity_scaling", "acceleration_limit"])
def test_a_trajectory_key_in_the_planner_block_is_refused_naming_the_scenario_group(key):
    value = {"max_deviation": 0.05} if key == "trajectory" else 0.5
    with pytest.raises(SettingsError) as e:
        PlannerSettings.from_dict({key: value}, where="config/x.yaml: key 'planner'")
    msg = str(e.value)
    assert "config/x.yaml" in msg and repr(key) in msg and "top-level group 'trajectory'" in msg


def test_a_saved_ranking_is_not_loaded_for_another_padding(tmp_path):
    from mpv_planner.errors import RoadmapError
    from mpv_planner.model.scenario import load_scenario
    from mpv_planner.planning.planner import MPVPlanner

    setup = load_scenario("cluttered").setup()
    settings = PlannerSettings.from_dict(
        {"seed": 1, "roadmap": {"samples": 200}, "ranking": {"max_paths": 3}, "collision": {"resolution": 0.05}}
    )
    planner = MPVPlanner(setup.robot, setup.world, setup.cspace, settings)
    planner.rank(setup.start, setup.goal)
    saved = tmp_path / "ranking.npz"
    planner.save(saved)
    MPVPlanner(setup.robot, setup.world, setup.cspace, settings).load(saved, setup.start, setup.goal)
    padded = MPVPlanner(setup.robot, setup.world, setup.cspace, settings.replace(collision={"padding": 0.01}))
    # its edges were validated without the clearance: loaded, they would be taken for valid
    with pytest.raises(RoadmapError, match="differs in: settings"):
        padded.load(saved, setup.start, setup.goal)
