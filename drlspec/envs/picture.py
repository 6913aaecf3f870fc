"""``render()`` of the Gymnasium and PettingZoo views: the episode so far, drawn as ``drlspec render`` draws it.

The pictures (3D mountain car on its surface, the SCARA arm from above, the robot-soccer
fields) are :class:`drlspec.experiments.render.Scene`'s; this module only keeps the
episode's states and turns the scene into an RGB array or a window.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from drlspec.envs.views import EnvDescription

RENDER_MODES = ("human", "rgb_array")
RENDER_FPS = 10
"""Frames per second of the ``human`` window."""


class Painter:
    """The states of the current episode and the picture of the latest one."""

    def __init__(self, description: EnvDescription, mode: str) -> None:
        self.description, self.mode = description, mode
        self.states: list[np.ndarray] = []
        self._window: Any = None

    def restart(self, state: np.ndarray) -> None:
        """A new episode starting at ``state``."""
        self.states = [state.copy()]

    def record(self, state: np.ndarray) -> None:
        """The episode went on to ``state``."""
        self.states.append(state.copy())

    def _draw_on(self, figure: Any) -> None:
        from drlspec.experiments.render import Scene

        figure.clear()
        ax = figure.add_subplot()
        Scene(self.description, self.states).setup(ax)(len(self.states) - 1)

    def draw(self) -> np.ndarray | None:
        """The latest frame as an (H, W, 3) uint8 array, or shown in a window (``human``)."""
        if not self.states:
            raise RuntimeError("render() before reset(): there is no state to draw yet")
        if self.mode == "rgb_array":
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure

            figure = Figure(figsize=(4, 4), dpi=72)
            canvas = FigureCanvasAgg(figure)
            self._draw_on(figure)
            canvas.draw()
            return np.asarray(canvas.buffer_rgba())[..., :3].copy()
        import matplotlib.pyplot as plt

        if self._window is None:
            plt.ion()
            self._window = plt.figure(figsize=(4, 4))
        self._draw_on(self._window)
        plt.pause(1 / RENDER_FPS)
        return None

    def close(self) -> None:
        """Close the ``human`` window."""
        if self._window is not None:
            import matplotlib.pyplot as plt

            plt.close(self._window)
            self._window = None
