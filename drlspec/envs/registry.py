"""Built-in simulators: their names, variables, action inputs, parameter schemas and couplings.

A spec with ``dynamics: {kind: simulator, name: …}`` is validated against this registry.
Each simulator also declares its one-step dependency structure (which variables and
inputs each variable is computed from), so the validator can infer state subsets
(Proposition 2) without running anything.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pydantic import BaseModel, ConfigDict, Field

Dependencies = dict[str, frozenset[str]]


class SimulatorParameters(BaseModel):
    """Base of every simulator's parameter schema: unknown keys and NaN are errors."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)


@dataclass(frozen=True)
class SimulatorInfo:
    """What a simulator offers to a spec."""

    name: str
    description: str
    variables: dict[str, str]
    inputs: dict[str, str]
    parameters: type[SimulatorParameters]
    depends: Dependencies = field(default_factory=dict)
    events: frozenset[str] = frozenset()
    """Outputs that flag an event (a goal), which agents need not observe."""


def _all(*names: str) -> frozenset[str]:
    return frozenset(names)


class PushingParameters(SimulatorParameters):
    """Ball-pushing with a differential robot (thesis §5.3; facts §4)."""

    noise: float = Field(0.01, ge=0, le=1)
    field_size: float = Field(800.0, gt=0)
    goal_width: float = Field(150.0, gt=0)
    ball_friction: float = Field(15.0, ge=0)
    contact_radius: float = Field(65.0, gt=0)
    contact_angle: float = Field(35.0, gt=0, le=180)
    max_speed: tuple[float, float] = (60.0, 5.0)
    max_acceleration: tuple[float, float] = (30.0, 2.5)
    test_start: bool = False


class DribblingParameters(SimulatorParameters):
    """Ball-dribbling with an omnidirectional biped gait (thesis §5.4; facts §6)."""

    noise: float = Field(0.1, ge=0, le=1)
    field_length: float = Field(6000.0, gt=0)
    field_half_width: float = Field(3000.0, gt=0)
    target: tuple[float, float] = (8000.0, 0.0)
    ball_start: tuple[float, float] = (247.5, 0.0)
    ball_friction: float = Field(150.0, ge=0)
    contact_radius: float = Field(30.0, gt=0)
    max_speed: tuple[float, float, float] = (100.0, 40.0, 40.0)
    max_acceleration: tuple[float, float, float] = (33.3, 13.3, 20.0)


class KickingParameters(SimulatorParameters):
    """In-walk kicking toward a goal with the biped gait (thesis ch. 6; facts §8)."""

    noise: float = Field(0.01, ge=0, le=1)
    ball_start: tuple[float, float] = (1500.0, 0.0)
    goal_width: float = Field(1500.0, gt=0)
    ball_friction: float = Field(750.0, ge=0)
    contact_radius: float = Field(50.0, gt=0)
    max_speed: tuple[float, float, float] = (120.0, 70.0, 30.0)


_ROBOT_FRAME = ("rho", "gamma", "phi")
_POSES = ("robot_x", "robot_y", "robot_theta", "ball_x", "ball_y")


def _geometry_depends(inputs: tuple[str, ...], extra: tuple[str, ...] = ()) -> Dependencies:
    """Couplings at the level the thesis's learners see them.

    The robot-frame geometry (ρ, γ, φ) evolves from itself and the commanded velocities;
    the field poses from themselves and the same commands. (The exact simulator also
    carries accelerations and noise; the thesis models the agents' state as [ρ, γ, φ].)
    """
    frame = _all(*_ROBOT_FRAME, *inputs, *extra)
    poses = _all(*_POSES, *inputs, *extra)
    return {**{name: frame for name in _ROBOT_FRAME}, **{name: poses for name in _POSES}}


_OMNI_INPUTS = ("v_x", "v_y", "v_theta")

PUSHING = SimulatorInfo(
    name="differential_robot_pushing",
    description="differential robot pushing a ball into a goal on an 800 × 800 mm field",
    variables={
        "rho": "robot–ball distance (mm)",
        "gamma": "ball bearing in the robot frame (°)",
        "phi": "robot–ball–target alignment angle (°)",
        "omega": "current rotational speed (°/s)",
        "speed": "current linear speed (mm/s)",
        "robot_x": "robot x (mm)",
        "robot_y": "robot y (mm)",
        "robot_theta": "robot heading (°)",
        "ball_x": "ball x (mm)",
        "ball_y": "ball y (mm)",
        "goal": "1 on the step the ball crosses the goal line between the posts",
        "goal_offset": "|x| distance of the goal-line crossing from the goal centre (mm)",
    },
    inputs={"v_x": "requested linear speed (mm/s)", "d_omega": "rotational speed increment (°/s)"},
    parameters=PushingParameters,
    events=_all("goal", "goal_offset"),
    depends={
        **_geometry_depends(("v_x", "omega")),
        "omega": _all("omega", "d_omega"),
        "speed": _all("speed", "v_x"),
        "goal": _all(*_POSES),
        "goal_offset": _all(*_POSES),
    },
)

DRIBBLING = SimulatorInfo(
    name="biped_dribbling",
    description="biped robot dribbling a ball 6 m down the field (kinematic gait model)",
    variables={
        "rho": "robot–ball distance (mm)",
        "gamma": "ball bearing in the robot frame (°)",
        "phi": "robot–ball–target alignment angle (°)",
        "speed_x": "current forward speed (mm/s)",
        "speed_y": "current lateral speed (mm/s)",
        "speed_theta": "current turning speed (°/s)",
        "robot_x": "robot x (mm)",
        "robot_y": "robot y (mm)",
        "robot_theta": "robot heading (°)",
        "ball_x": "ball x (mm)",
        "ball_y": "ball y (mm)",
    },
    inputs={name: f"requested {name} velocity" for name in _OMNI_INPUTS},
    parameters=DribblingParameters,
    depends={
        **_geometry_depends(_OMNI_INPUTS),
        "speed_x": _all("speed_x", "v_x"),
        "speed_y": _all("speed_y", "v_y"),
        "speed_theta": _all("speed_theta", "v_theta"),
    },
)

KICKING = SimulatorInfo(
    name="biped_kicking",
    description="biped robot walking to the ball and kicking it in-walk toward the goal",
    variables={
        **{key: DRIBBLING.variables[key] for key in (*_ROBOT_FRAME, *_POSES)},
        "ball_speed": "ball speed (mm/s)",
        "goal": "1 when the ball has crossed the goal line between the posts",
        "shot_reward": "shaping term while the ball rolls toward the goal",
    },
    inputs={name: f"requested {name} velocity" for name in _OMNI_INPUTS},
    parameters=KickingParameters,
    events=_all("goal", "shot_reward"),
    depends={
        **_geometry_depends(_OMNI_INPUTS, ("ball_speed",)),
        "ball_speed": _all("ball_speed", *_POSES, *_OMNI_INPUTS),
        "goal": _all(*_POSES, "ball_speed"),
        "shot_reward": _all(*_POSES, "ball_speed"),
    },
)

SIMULATORS: dict[str, SimulatorInfo] = {sim.name: sim for sim in (PUSHING, DRIBBLING, KICKING)}
