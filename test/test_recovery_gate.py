"""The certified gate of a recovery (:mod:`mpv_planner.planning.recovery.gate`): every path a
recovery returns has every motion certified; on the thin-obstacle scenarios the path the
robot follows passes through a plate or a rod between two states that sampling at the
resolution (and the midpoints) checks, so sampling accepts it, certification does not,
and the gated recovery goes round it with no contact under brute-force FCL."""

from __future__ import annotations

import numpy as np
import pytest
from real_robots import ReferenceChecker

from mpv_planner.bench.fcl_reference import path_contacts
from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.model.resources import EXTRA_SCENARIO_NAMES, SCENARIO_NAMES
from mpv_planner.model.scenario import load_scenario
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.planning.trajectory_planning import timed_path

THIN = ("pr2_thin_plate", "pr2_thin_rod")
"""The scenarios whose change is a thin obstacle across the path the robot follows."""


def _ranked(name: str, gate: str, **collision) -> tuple[MPVPlanner, np.ndarray]:
    """The scenario's planner with ``gate``, ranked, its changes applied; and the reference
    (the active path in the changed C-space)."""
    sc = load_scenario(name)
    setup = sc.setup()
    p = MPVPlanner(setup.robot, setup.world, setup.cspace, sc.settings.replace(collision={"gate": gate, **collision}))
    p.rank(setup.start, setup.goal)
    active = p.initial_path().copy()
    p.apply(list(sc.changes))
    return p, p.cspace.constrain(active)


def _contacts(checker: CollisionChecker, path: np.ndarray, step: float) -> int:
    """States of ``path`` densified at ``step`` in contact under brute-force FCL on the
    robot's URDF geometry (independent of our kernels)."""
    return path_contacts(checker, path, step)


@pytest.fixture(scope="module", params=THIN)
def thin(request):
    return request.param


def test_sampling_accepts_the_motion_through_the_thin_obstacle_and_certification_refuses_it(thin):
    p, ref = _ranked(thin, "sampled")
    chk = p.checker
    assert chk.path_valid(ref) and chk.midpoints_valid(ref[:-1], ref[1:]).all(), "sampling at r misses it"
    proven = chk.certify(ref[:-1], ref[1:])
    assert (~proven).sum() == 1, proven
    k = int(np.argmin(proven))
    assert _contacts(chk, ref[k : k + 2], chk.resolution / 64) > 0, "the refused motion does pass through it"
    assert _contacts(chk, ref[: k + 1], chk.resolution / 16) == 0, "the path up to it does not"


def test_the_sampled_gate_returns_the_path_through_the_thin_obstacle(thin):
    p, _ = _ranked(thin, "sampled")
    r = p.recover(census=False)
    assert r.method == "kept" and r.proof == "sampled" and r.certified_motions == 0
    assert _contacts(p.checker, r.path, p.checker.resolution / 16) > 0


def test_the_certified_gate_returns_a_path_round_the_thin_obstacle_with_no_contact_under_fcl(thin):
    p, ref = _ranked(thin, "certified")
    r = p.recover(census=False)
    assert r.success and r.method != "kept" and r.proof == "certified", r.reason
    assert r.gate_rejected[0] == "kept" and r.certified_motions >= len(ref) - 1
    assert r.certify_time_s > 0.0
    assert p.checker.certify(r.path[:-1], r.path[1:]).all()
    assert _contacts(p.checker, r.path, p.checker.resolution / 16) == 0
    d = r.to_dict(
        cspace=p.cspace, resolution=p.checker.resolution, obstacles=[], scenario=thin, robot="pr2", urdf="",
        initial_path=ref, rank_time_s=0.0,
    )  # fmt: skip
    assert d["proof"] == "certified" and d["gate_rejected"][0] == "kept" and d["certify_time_ms"] > 0.0


def test_the_trajectory_of_a_gated_path_has_its_blends_certified_and_no_contact_under_fcl(thin):
    p, _ = _ranked(thin, "certified")
    r = p.recover(census=False)
    tr = timed_path(p.checker, r.reduced_path, load_scenario(thin).trajectory)
    g = tr.geometry
    assert (g.arc_of_corner >= 0).any()
    # the executed curve: every arc and line at 1/64 of the resolution
    s = np.linspace(0.0, g.total_length, int(np.ceil(64 * g.total_length / p.checker.resolution)) + 1)
    executed = p.cspace.lift(g.positions(s))
    fcl = ReferenceChecker(p.checker.robot, list(p.checker.world), frozenset(p.checker.allowed))
    assert not any(fcl.colliding(q) for q in p.cspace.to_robot(executed))


def test_with_certified_motions_the_gate_adds_no_second_pass():
    sc = load_scenario("cluttered")
    setup = sc.setup()
    p = MPVPlanner(setup.robot, setup.world, setup.cspace, sc.settings.replace(collision={"motion_check": "certified"}))
    p.rank(setup.start, setup.goal)
    p.apply(list(sc.changes))
    r = p.recover(census=False)
    assert r.success and r.proof == "certified", r.reason
    assert r.certified_motions == 0 and r.certify_time_s == 0.0 and r.gate_rejected == ()
    assert p.checker.certify(r.path[:-1], r.path[1:]).all()


def test_the_gate_refuses_what_the_checker_cannot_certify_and_the_recovery_moves_on():
    p, ref = _ranked("pr2_thin_rod", "certified")
    r = p.recover(census=False)
    assert "the gate refused 1 kept path(s) (1 motion(s) not certified)" in r.reason, r.reason
    assert r.violated_stretches == 1 and r.violated_states == 0
    assert r.success and r.proof == "certified" and p.checker.certify(r.path[:-1], r.path[1:]).all()


def test_a_stage_whose_every_path_the_gate_refuses_runs_again_with_every_motion_certified():
    from unittest import mock

    from mpv_planner.planning.recovery.local import LocalStage

    p, ref = _ranked("pr2_thin_rod", "certified")
    runs: list[bool] = []
    real = LocalStage.run

    def run(self, ctx, found=()):
        runs.append(ctx.checker.motion.certified)
        return real(self, ctx, found)

    with mock.patch.object(LocalStage, "run", run):
        r = p.recover(census=False)
    # the kept reference through the rod is refused; the local repair's sampled detours
    # are refused too, and the local repair runs again with certified motions
    assert runs == [False, True], r.reason
    assert "again with every motion certified" in r.reason
    assert r.success and r.proof == "certified" and p.checker.certify(r.path[:-1], r.path[1:]).all()


@pytest.mark.slow
@pytest.mark.parametrize("name", SCENARIO_NAMES + EXTRA_SCENARIO_NAMES)
def test_every_returned_path_of_every_bundled_scenario_has_no_contact_under_fcl_at_a_sixteenth_of_r(name):
    from mpv_planner.bench.scenario_run import run_scenario

    for seed in range(1, 16):
        run = run_scenario(name, seed=seed, census=False)
        r, chk = run.result, run.planner.checker
        assert r.success and r.proof == "certified", (seed, r.reason)
        assert path_contacts(chk, r.path, chk.resolution / 16) == 0, (seed, r.method)
