"""Pictures of scenario runs and of their recordings (matplotlib, headless)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from mpv_planner.bench.scenario_run import ScenarioRun  # noqa: E402
from mpv_planner.model.world import Obstacle  # noqa: E402


def _footprint(o: Obstacle) -> np.ndarray | None:
    """XY outline of an obstacle seen from above (boxes and cylinders with any yaw)."""
    R = o.rotation
    c = np.asarray(o.xyz)
    if o.shape == "box":
        hx, hy, hz = np.asarray(o.size) / 2
        corners = np.array([[x, y, z] for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)])
    elif o.shape == "cylinder":
        r, length = o.size
        t = np.linspace(0, 2 * np.pi, 24, endpoint=False)
        ring = np.stack([r * np.cos(t), r * np.sin(t), np.zeros_like(t)], 1)
        corners = np.vstack([ring + [0, 0, length / 2], ring - [0, 0, length / 2]])
    else:
        return None
    pts = (corners @ R.T + c)[:, :2]
    from scipy.spatial import ConvexHull

    return pts[ConvexHull(pts).vertices]


def _draw_obstacles(ax, obstacles, color, label) -> None:
    first = True
    for o in obstacles:
        lab = label if first else None
        first = False
        if o.shape == "sphere":
            ax.add_patch(Circle(o.xyz[:2], o.size[0], color=color, alpha=0.5, label=lab))
        else:
            outline = _footprint(o)
            if outline is not None:  # shapes without a footprint (meshes) are not drawn
                ax.add_patch(Polygon(outline, closed=True, color=color, alpha=0.5, label=lab))


def plot_run(run: ScenarioRun, path: str | Path) -> Path:
    """Write a PNG of the initial and the recovery path of a scenario run.

    The planar robot is drawn as its linkage along both paths over the workspace
    (old obstacles grey, obstacles that the change added or moved red), like the
    paper's Fig. 5; other robots as end-effector traces in 3D.
    """
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    robot = run.setup.robot
    cs0 = run.setup.cspace
    old = {o.name: o for o in run.setup.world}
    new = [o for o in run.planner.world if old.get(o.name) != o]
    kept = [o for o in run.planner.world if old.get(o.name) == o]
    removed = [o for n, o in old.items() if n not in run.planner.world]
    init_q = cs0.to_robot(run.initial_path)
    rec_q = cs0.to_robot(run.result.path) if len(run.result.path) else np.zeros((0, robot.dof))
    ee = robot.link_index(robot.end_effector_link)
    title = (
        f"{run.scenario.name}: initial {len(run.initial_path)} nodes, recovery "
        f"{run.result.method} {run.result.nodes} nodes"
    )
    if robot.name == "planar_3dof":
        fig, ax = plt.subplots(figsize=(7, 7))
        _draw_obstacles(ax, kept, "0.55", "obstacles")
        _draw_obstacles(ax, removed, "0.85", "removed")
        _draw_obstacles(ax, new, "tab:red", "new / moved")
        chain = [robot.link_index(n) for n in ("link1", "link2", "link3", "tool_link") if n in robot.link_names]
        for Q, color, label in ((init_q, "tab:blue", "initial path"), (rec_q, "tab:green", "recovery path")):
            if not len(Q):
                continue
            P = robot.fk_rp(Q)[1][:, chain, :2]
            for i, pts in enumerate(P):
                ax.plot(pts[:, 0], pts[:, 1], "-", color=color, alpha=0.15 + 0.6 * (i in (0, len(P) - 1)), lw=2)
            tip = robot.fk_rp(_densify(Q, 0.02))[1][:, chain[-1], :2]  # the tip's real curve
            ax.plot(tip[:, 0], tip[:, 1], "-", color=color, label=label)
            ax.plot(P[:, -1, 0], P[:, -1, 1], "o", color=color, ms=3)
        ax.plot(*robot.fk_rp(init_q[:1])[1][0, ee, :2], "s", color="red", ms=9, label="start")
        ax.plot(*robot.fk_rp(init_q[-1:])[1][0, ee, :2], "s", color="blue", ms=9, label="goal")
        ax.set_aspect("equal")
        ax.set_xlim(-1.4, 1.4)
        ax.set_ylim(-1.4, 1.4)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    else:
        fig = plt.figure(figsize=(8, 7))
        ax = fig.add_subplot(projection="3d")
        for Q, color, label in ((init_q, "tab:blue", "initial path"), (rec_q, "tab:green", "recovery path")):
            if not len(Q):
                continue
            dense = _densify(Q, 0.02)
            P = robot.fk_rp(dense)[1][:, ee]
            ax.plot(P[:, 0], P[:, 1], P[:, 2], "-", color=color, label=f"{label} ({robot.end_effector_link})")
            W = robot.fk_rp(Q)[1][:, ee]
            ax.scatter(W[:, 0], W[:, 1], W[:, 2], color=color, s=8)
        for group, color in ((kept, "0.5"), (new, "tab:red")):
            for o in group:
                ax.scatter(*o.xyz, color=color, s=60, marker="s")
                ax.text(*o.xyz, o.name, fontsize=7, color=color)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def _densify(Q: np.ndarray, step: float) -> np.ndarray:
    parts = [Q[:1]]
    for a, b in zip(Q[:-1], Q[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        parts.append(a + np.linspace(0, 1, n + 1)[1:, None] * (b - a))
    return np.vstack(parts)


def plot_recording(mcap_path: str | Path, path: str | Path) -> Path:
    """Write a PNG of a ``mpv demo --record`` file: the recorded ``/joint_states`` over time.

    One line per joint; dashed vertical lines where a change message was sent (on a topic
    ending in ``/obstacles`` or ``/joint_faults``), dotted ones where a trajectory arrived.

    Args:
        mcap_path: the MCAP recording.
        path: PNG file to write.

    Returns:
        The path written.
    """
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    t: list[int] = []
    q: list[list[float]] = []
    names: list[str] = []
    changes: list[int] = []
    arrivals: list[int] = []
    with open(mcap_path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _, channel, message, msg in reader.iter_decoded_messages(log_time_order=True):
            if channel.topic == "/joint_states":
                names = list(msg.name)
                t.append(message.log_time)
                q.append(list(msg.position))
            elif channel.topic.endswith(("/obstacles", "/joint_faults")):
                changes.append(message.log_time)
            elif channel.topic.endswith("/trajectory"):
                arrivals.append(message.log_time)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(9, 4))
    t0 = t[0] if t else 0
    for j, name in enumerate(names):
        ax.plot([(x - t0) / 1e9 for x in t], [row[j] for row in q], label=name)
    for k, x in enumerate(changes):
        ax.axvline((x - t0) / 1e9, color="k", linestyle="--", linewidth=0.8, label="change sent" if k == 0 else None)
    for k, x in enumerate(arrivals):
        ax.axvline((x - t0) / 1e9, color="g", linestyle=":", linewidth=0.8, label="trajectory" if k == 0 else None)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("joint position [rad]")
    ax.set_title(f"Recorded /joint_states ({Path(mcap_path).name})")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
