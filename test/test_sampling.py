"""Roadmap samplers: uniform and the narrow-passage ones, and their mix."""

import numpy as np
import pytest
from planar_pillars import PILLARS

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.errors import RoadmapError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.sampling import SAMPLERS, SamplerMix, _bridge_batch, samples_near, uniform_samples

WALLS = [
    *PILLARS,
    Obstacle("w1", "box", (0.3, 0.3, 0.6), (0.6, -0.5, 0.3)),
    Obstacle("w2", "sphere", (0.2,), (-0.6, -0.6, 0.2)),
]


@pytest.fixture(scope="module")
def checker():
    robot = RobotModel.from_name("planar_3dof")
    cs = ConfigurationSpace.from_robot(robot)
    return CollisionChecker(
        robot, World.from_obstacles(WALLS, frame=robot.root_link), cs, CheckerSettings(resolution=0.02)
    )


@pytest.mark.parametrize("kind", SAMPLERS)
def test_every_sampler_returns_valid_states_inside_the_bounds(checker, kind):
    mix = SamplerMix(((kind, 1.0),), sigma=0.2)
    Q = mix.sample(checker, np.random.default_rng(3), 200, 100_000)
    assert Q.shape == (200, 3)
    assert checker.are_valid(Q).all() and checker.cspace.within_bounds(Q).all()


@pytest.mark.parametrize("kind", ["gaussian", "obstacle"])
def test_narrow_passage_samplers_lie_closer_to_the_obstacles_than_uniform_ones(checker, kind):
    rng = np.random.default_rng(5)
    uniform = np.median(checker.clearances(uniform_samples(checker, rng, 300, 100_000)))
    narrow = SamplerMix(((kind, 1.0),), sigma=0.2).sample(checker, np.random.default_rng(5), 300, 100_000)
    assert np.median(checker.clearances(narrow)) < uniform


def test_the_bridge_test_samples_nothing_in_free_space_and_something_among_obstacles(checker):
    robot = checker.robot
    free = CollisionChecker(robot, World(frame=robot.root_link), checker.cspace, CheckerSettings(resolution=0.02))
    assert len(_bridge_batch(free, np.random.default_rng(2), 2000, 0.2)) == 0
    found = _bridge_batch(checker, np.random.default_rng(2), 2000, 0.2)
    assert len(found) > 0 and checker.are_valid(found).all()


def test_a_uniform_mix_draws_exactly_the_uniform_samples(checker):
    a = SamplerMix().sample(checker, np.random.default_rng(9), 50, 10_000)
    b = uniform_samples(checker, np.random.default_rng(9), 50, 10_000)
    np.testing.assert_array_equal(a, b)


def test_shares_split_the_count_by_weight_and_sum_to_it():
    mix = SamplerMix((("uniform", 0.5), ("gaussian", 0.2), ("bridge", 0.2), ("obstacle", 0.1)))
    assert mix.shares(10) == {"uniform": 5, "gaussian": 2, "bridge": 2, "obstacle": 1}
    assert sum(mix.shares(7).values()) == 7


def test_path_samples_are_valid_and_near_the_path(checker):
    path = uniform_samples(checker, np.random.default_rng(4), 3, 10_000)  # valid states; the motions need not be
    Q = samples_near(checker, np.random.default_rng(1), path, 100, 0.05)
    assert len(Q) == 100 and checker.are_valid(Q).all()
    dense = np.vstack([checker.cspace.discretize(a, b, 0.01) for a, b in zip(path[:-1], path[1:])])
    nearest = np.min(np.linalg.norm(Q[:, None, :] - dense[None], axis=2), axis=1)
    assert np.max(nearest) < 0.05 * 6  # six standard deviations in three joints


def test_a_mix_rejects_unknown_samplers_and_zero_weights():
    with pytest.raises(RoadmapError, match="unknown sampler 'halton'"):
        SamplerMix((("halton", 1.0),))
    with pytest.raises(RoadmapError, match="must not all be zero"):
        SamplerMix((("uniform", 0.0),))
