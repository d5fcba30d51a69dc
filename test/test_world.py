import math

import numpy as np
import pytest

from mpv_planner.errors import MpvError, WorldError
from mpv_planner.model.world import Obstacle, World, rpy_to_matrix


def _world():
    return World.from_obstacles(
        [Obstacle("a", "box", (1, 1, 1), (1, 0, 0)), Obstacle("b", "sphere", (0.5,), (0, 2, 0))], frame="base_link"
    )


def test_add_move_remove_change_the_version_each_time():
    w = _world()
    assert w.version == 0
    w.add(Obstacle("c", "cylinder", (0.1, 1.0)))
    w.move("a", (2, 0, 0), (0, 0, 1.0))
    w.remove("b")
    assert w.version == 3
    assert w.names == ("a", "c")
    assert w.get("a").xyz == (2.0, 0.0, 0.0)
    assert w.get("a").rpy == (0.0, 0.0, 1.0)


def test_move_without_rpy_keeps_orientation():
    w = World.from_obstacles([Obstacle("a", "box", (1, 1, 1), (0, 0, 0), (0.1, 0.2, 0.3))])
    w.move("a", (1, 1, 1))
    assert w.get("a").rpy == (0.1, 0.2, 0.3)


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(name="x", shape="box", size=(1, 0, 1)),
        dict(name="x", shape="box", size=(1, -1, 1)),
        dict(name="x", shape="sphere", size=(float("nan"),)),
        dict(name="x", shape="cylinder", size=(0.1,)),
        dict(name="x", shape="cone", size=(1,)),
        dict(name="", shape="box", size=(1, 1, 1)),
        dict(name="x", shape="box", size=(1, 1, 1), xyz=(0, float("inf"), 0)),
        dict(name="x", shape="box", size=(1, 1, 1), rpy=(0, 0)),
    ],
)
def test_invalid_obstacle_raises_world_error(kwargs):
    with pytest.raises(WorldError):
        Obstacle(**kwargs)


def test_unknown_shape_message_lists_valid_shapes():
    with pytest.raises(WorldError, match="box, sphere, cylinder"):
        Obstacle("x", "cone", (1,))


def test_duplicate_obstacle_raises_and_world_is_unchanged():
    w = _world()
    before = (w.obstacles, w.version)
    with pytest.raises(WorldError, match="already exists"):
        w.add(Obstacle("a", "sphere", (0.1,)))
    assert (w.obstacles, w.version) == before


@pytest.mark.parametrize("op", ["move", "remove", "get"])
def test_unknown_obstacle_raises_naming_the_valid_ones_and_world_is_unchanged(op):
    w = _world()
    before = (w.obstacles, w.version)
    with pytest.raises(WorldError, match="valid obstacles: a, b"):
        if op == "move":
            w.move("zz", (0, 0, 0))
        else:
            getattr(w, op)("zz")
    assert (w.obstacles, w.version) == before


def test_move_to_nan_raises_and_world_is_unchanged():
    w = _world()
    before = (w.obstacles, w.version)
    with pytest.raises(MpvError):
        w.move("a", (float("nan"), 0, 0))
    assert (w.obstacles, w.version) == before


def test_rpy_matrix_matches_urdf_convention():
    r, p, y = 0.3, -0.2, 1.1
    Rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    Ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    Rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    np.testing.assert_allclose(rpy_to_matrix((r, p, y)), Rz @ Ry @ Rx, atol=1e-12)


def test_copy_is_independent():
    w = _world()
    c = w.copy()
    c.remove("a")
    assert "a" in w and "a" not in c


def test_to_list_has_the_json_contract_fields():
    d = World.from_obstacles([Obstacle("c", "cylinder", (0.1, 2.0), (1, 2, 3))]).to_list()[0]
    assert d == {
        "name": "c",
        "type": "cylinder",
        "radius": 0.1,
        "length": 2.0,
        "xyz": [1.0, 2.0, 3.0],
        "rpy": [0.0, 0.0, 0.0],
    }
