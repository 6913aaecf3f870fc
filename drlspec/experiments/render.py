"""Watch a trained scheme: one greedy episode of a stored policy as a GIF (and a PNG strip of frames).

Drawn from the state vector, by the names of the generated env's ``DESCRIPTION``: the soccer
worlds (pushing, dribbling, kicking) as the field seen from above with the goal, the ball and
the robot with its heading; 3D mountain car as the car on the contour map of its surface;
SCARA as its arm seen from above reaching for the goal.  Frame k shows state s_k, so a
T-step episode has T + 1 frames.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
from matplotlib.animation import PillowWriter
from matplotlib.axes import Axes
from matplotlib.patches import Circle, Rectangle

from drlspec.errors import UsageError
from drlspec.experiments.evaluate import choose_run, evaluation_world, variant_folder
from drlspec.experiments.policies import GreedyAgent, GreedyEpisode, greedy_episode, load_policy, policy_file

STRIP_FRAMES = 8
"""Frames in the PNG strip, evenly spaced over the episode."""
FPS = 10
"""GIF frames per second (the worlds step every 0.2 s, so about 2× real time)."""


@dataclass(frozen=True)
class Rendered:
    """What :func:`render` wrote."""

    label: str
    run: int
    steps: int
    frames: int
    gif: Path
    strip: Path | None


def spec_scheme(spec: str, variant: str) -> ModuleType:
    """The scheme module ``variant`` of the spec as it is now (generated into the code cache)."""
    from drlspec.codegen.render import build_package
    from drlspec.experiments.cache import cached_scheme
    from drlspec.spec.build import load_spec

    return cached_scheme(build_package(load_spec(spec)), variant)


class Scene:
    """One world's picture: the static background drawn once per axes, then the moving parts per frame."""

    def __init__(self, scheme: ModuleType | Any, states: list[np.ndarray]) -> None:
        """``scheme``: anything whose ``reset`` is the generated env's (a scheme module, an ``EnvDescription``)."""
        reset = getattr(scheme.reset, "py_func", scheme.reset)
        self.env = sys.modules[reset.__module__]
        self.index = {name: i for i, name in enumerate(self.env.DESCRIPTION.vector_names)}
        self.states = states
        self.parameters: dict[str, Any] = getattr(self.env, "SIMULATOR_PARAMETERS", {})
        self.kind = self._kind()

    def value(self, k: int, name: str) -> float:
        """State variable ``name`` of s_k."""
        return float(self.states[k][self.index[name]])

    def _kind(self) -> str:
        if {"robot_x", "robot_y", "robot_theta", "ball_x", "ball_y"} <= self.index.keys():
            return "soccer"
        if self.env.NAME == "mountain_car_3d":
            return "car"
        if {"t1", "tool_x", "tool_y", "goal_x", "goal_y"} <= self.index.keys():
            return "arm"
        raise UsageError(f"no picture for the world {self.env.NAME!r} (its state has no robot, car or arm)")

    def setup(self, ax: Axes) -> Callable[[int], None]:
        """Draw the background on ``ax``; returns the function that shows frame k (state s_k)."""
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
        title = ax.set_title("", fontsize=9)
        path = ax.plot([], [], color="0.6", linewidth=0.8)[0]
        xy = {"soccer": ("robot_x", "robot_y"), "car": ("x", "y"), "arm": ("tool_x", "tool_y")}[self.kind]
        trail = np.array([[self.value(k, xy[0]), self.value(k, xy[1])] for k in range(len(self.states))])
        moving = {"soccer": self._soccer, "car": self._car, "arm": self._arm}[self.kind](ax)

        def show(k: int) -> None:
            title.set_text(f"t = {k}")
            path.set_data(trail[: k + 1, 0], trail[: k + 1, 1])
            moving(k)

        return show

    def _soccer(self, ax: Axes) -> Callable[[int], None]:
        (x0, x1), (y0, y1) = self._soccer_bounds()
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        self._goal(ax)
        size = 0.04 * max(x1 - x0, y1 - y0)
        robot = Circle((0, 0), size, color="tab:blue", alpha=0.8)
        ax.add_patch(robot)
        heading = ax.plot([], [], color="navy", linewidth=2)[0]
        ball = Circle((0, 0), size / 2, color="tab:orange")
        ax.add_patch(ball)

        def move(k: int) -> None:
            rx, ry, theta = (self.value(k, n) for n in ("robot_x", "robot_y", "robot_theta"))
            robot.set_center((rx, ry))
            tip = (rx + 2.5 * size * math.cos(math.radians(theta)), ry + 2.5 * size * math.sin(math.radians(theta)))
            heading.set_data([rx, tip[0]], [ry, tip[1]])
            ball.set_center((self.value(k, "ball_x"), self.value(k, "ball_y")))

        return move

    def _soccer_bounds(self) -> tuple[tuple[float, float], tuple[float, float]]:
        field = self.parameters.get("field_size")
        if field is not None:
            return (0.0, float(field)), (-0.08 * field, float(field))
        xs = [self.value(k, n) for k in range(len(self.states)) for n in ("robot_x", "ball_x")]
        ys = [self.value(k, n) for k in range(len(self.states)) for n in ("robot_y", "ball_y")]
        pad = 0.1 * max(max(xs) - min(xs), max(ys) - min(ys), 500.0)
        return (min(xs) - pad, max(xs) + pad), (min(ys) - pad, max(ys) + pad)

    def _goal(self, ax: Axes) -> None:
        if "field_size" in self.parameters and "goal_width" in self.parameters:  # pushing: goal on the edge y = 0
            field, width = float(self.parameters["field_size"]), float(self.parameters["goal_width"])
            ax.add_patch(Rectangle((0, 0), field, field, fill=False, color="green"))
            ax.plot([field / 2 - width / 2, field / 2 + width / 2], [0, 0], color="red", linewidth=4)
        elif "target" in self.parameters:  # dribbling: the target point the ball is taken to
            tx, ty = self.parameters["target"]
            ax.plot([tx], [ty], marker="*", color="red", markersize=12)
            if hasattr(self.env, "goal_line"):
                ax.axvline(float(self.env.goal_line), color="red", linewidth=1)

    def _car(self, ax: Axes) -> Callable[[int], None]:
        grid = np.linspace(-1.2, 0.6, 60)
        gx, gy = np.meshgrid(grid, grid)
        ax.contourf(gx, gy, np.sin(3 * gx) + np.sin(3 * gy), levels=12, cmap="terrain")
        goal = float(getattr(self.env, "goal_position", 0.5))
        ax.add_patch(Rectangle((goal, goal), 0.6 - goal, 0.6 - goal, fill=False, color="red", linewidth=2))
        ax.set_xlim(-1.2, 0.6)
        ax.set_ylim(-1.2, 0.6)
        car = ax.plot([], [], marker="o", color="black", markersize=8)[0]
        return lambda k: car.set_data([self.value(k, "x")], [self.value(k, "y")])

    def _arm(self, ax: Axes) -> Callable[[int], None]:
        link = 20.0  # the generated kinematics: tool = l·(cos t1, sin t1) + l·(cos(t1+t2), sin(t1+t2))
        ax.set_xlim(-2.1 * link, 2.1 * link)
        ax.set_ylim(-2.1 * link, 2.1 * link)
        arm = ax.plot([], [], color="tab:blue", linewidth=3, marker="o")[0]
        goal = ax.plot([], [], marker="*", color="red", markersize=12)[0]

        def move(k: int) -> None:
            t1 = self.value(k, "t1")
            xs = [0.0, link * math.cos(t1), self.value(k, "tool_x")]
            ys = [0.0, link * math.sin(t1), self.value(k, "tool_y")]
            arm.set_data(xs, ys)
            goal.set_data([self.value(k, "goal_x")], [self.value(k, "goal_y")])

        return move


def _pyplot() -> Any:
    """pyplot, drawing off-screen (chosen when drawing starts, as :mod:`.plots` does)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def write_gif(scene: Scene, path: Path) -> int:
    """The animation of every frame; returns the number of frames."""
    plt = _pyplot()
    figure, ax = plt.subplots(figsize=(4, 4), dpi=72)
    show = scene.setup(ax)
    ax.set_xticks([])  # tick labels cost two thirds of a frame's drawing and do not change
    ax.set_yticks([])
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = PillowWriter(fps=FPS)
    with writer.saving(figure, str(path), dpi=72):
        for k in range(len(scene.states)):
            show(k)
            writer.grab_frame()
    plt.close(figure)
    return len(scene.states)


def write_strip(scene: Scene, path: Path) -> None:
    """A row of :data:`STRIP_FRAMES` frames spread over the episode (first and last included)."""
    plt = _pyplot()
    picks = sorted(set(np.linspace(0, len(scene.states) - 1, STRIP_FRAMES).round().astype(int).tolist()))
    figure, axes = plt.subplots(1, len(picks), figsize=(2.2 * len(picks), 2.4), dpi=80, squeeze=False)
    for ax, k in zip(axes[0], picks, strict=True):
        scene.setup(ax)(k)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)


def play(scheme: ModuleType, policy_path: Path, seed: int) -> GreedyEpisode:
    """One recorded greedy episode of the stored policy (refused if stale for ``scheme``)."""
    agent = GreedyAgent(scheme, load_policy(policy_path))
    world, _ = evaluation_world(scheme)
    return greedy_episode(world, agent, np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed))), record=True)


def render(
    spec: str,
    results: Path,
    variant: str,
    out: Path,
    *,
    run: int | None = None,
    strip: Path | None = None,
    seed: int = 0,
) -> Rendered:
    """Animate one greedy episode of ``variant``'s run ``run`` (default: the best run) into ``out``."""
    scheme = spec_scheme(spec, variant)
    number, file, _, _ = choose_run(variant_folder(results, variant), run, scheme)
    episode = play(scheme, policy_file(file), seed)
    scene = Scene(scheme, episode.states)
    frames = write_gif(scene, out)
    if strip is not None:
        write_strip(scene, strip)
    return Rendered(variant, number, episode.steps, frames, out, strip)
