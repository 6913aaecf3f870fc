"""The simulator catalogue: each built-in simulator's variables, inputs, parameters and couplings.

A spec with ``dynamics: {kind: simulator, name: …}`` is validated against this catalogue and
generated from it. Each simulator also declares its one-step dependency structure (which
variables and inputs each variable is computed from), so the validator can infer state
subsets (Proposition 2) without running anything. The physics lives in
:mod:`drlspec.envs.simulators`; this module only describes it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

from drlspec.spec.common import FROM_A_LIST

Dependencies = dict[str, frozenset[str]]


class SimulatorParameters(BaseModel):
    """Base of every simulator's parameter schema: unknown keys, NaN and values of another type are errors.

    Types are strict, as in the spec models: a quoted number is not a number; a YAML list stands for a tuple.
    """

    model_config = ConfigDict(
        extra="forbid", allow_inf_nan=False, frozen=True, use_attribute_docstrings=True, strict=True
    )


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
    indices: tuple[str, ...] = ()
    """Per-episode performance indices the simulator computes (``performance: {kind: simulator, name: …}``)."""
    agrees_with: dict[str, str] = field(default_factory=dict)
    """Simulator parameter → the spec parameter holding the same quantity for the spec's expressions
    (pushing: the field side the world uses and the one the terminal tests use); they must be equal."""
    kinematic_only: frozenset[str] = frozenset()
    """Parameters only the ``kinematic`` world reads (its contact rule); ``world: pymunk`` contacts by collision."""


def _all(*names: str) -> frozenset[str]:
    return frozenset(names)


class PushingParameters(SimulatorParameters):
    """Ball-pushing with a differential robot (thesis §5.3; docs/code-facts.md §4)."""

    noise: float = Field(0.01, ge=0, le=1)
    """Overall noise level NOISE in [0, 1]; it scales the actuation, ball and perception noise."""
    field_size: float = Field(800.0, gt=0)
    """Side of the square field (mm); robot or ball leaving it ends the episode."""
    goal_width: float = Field(150.0, gt=0)
    """Distance between the goal posts (mm); the goal lies on the field edge y = 0."""
    ball_friction: float = Field(15.0, ge=0)
    """Ball deceleration F_r (mm/s²): V_b ← √(V_b² − 2·F_r·V_b·Ts) every step."""
    contact_radius: float = Field(65.0, gt=0)
    """The robot pushes the ball when the robot–ball distance ρ is below this (mm) and |γ| ≤ `contact_angle`."""
    contact_angle: float = Field(35.0, gt=0, le=180)
    """Largest ball bearing |γ| (°) at which the robot pushes the ball (with ρ < `contact_radius`)."""
    max_speed: Annotated[tuple[float, float], FROM_A_LIST] = (60.0, 5.0)
    """Speed limits (v_x mm/s, ω °/s)."""
    max_acceleration: Annotated[tuple[float, float], FROM_A_LIST] = (30.0, 2.5)
    """Largest change of (v_x, ω) in one step."""
    ball_start: Annotated[tuple[float, float], FROM_A_LIST] = (400.0, 200.0)
    """Initial ball position (x, y) in mm."""
    observation_limits: Annotated[tuple[float, float, float, float], FROM_A_LIST] = (800.0, 45.0, 45.0, 5.0)
    """ρ, |γ|, |φ|, |ω| bounds the perceived values are clipped to (the original's feature box)."""
    test_start: bool = False
    """Draw the robot's start pose from the greedy-test distribution instead of the training one."""


class DribblingParameters(SimulatorParameters):
    """Ball-dribbling with an omnidirectional biped gait (thesis §5.4; docs/code-facts.md §6)."""

    noise: float = Field(0.1, ge=0, le=1)
    """Overall noise level NOISE in [0, 1]; it scales the actuation, ball and perception noise."""
    target: Annotated[tuple[float, float], FROM_A_LIST] = (8000.0, 0.0)
    """Point (x, y) in mm the alignment angle φ refers to."""
    ball_start: Annotated[tuple[float, float], FROM_A_LIST] = (247.5, 0.0)
    """Initial ball position (x, y) in mm."""
    ball_friction: float = Field(150.0, ge=0)
    """Ball deceleration F_r (mm/s²): V_b ← √(V_b² − 2·F_r·V_b·Ts) every step."""
    contact_radius: float = Field(30.0, gt=0)
    """The robot kicks the ball when the robot–ball distance ρ is below this (mm)."""
    max_speed: Annotated[tuple[float, float, float], FROM_A_LIST] = (100.0, 40.0, 40.0)
    """Speed limits (v_x mm/s, v_y mm/s, v_θ °/s) of the gait."""
    min_forward_speed: float = Field(1.0, ge=0)
    """The gait's forward speed offset: v_x never drops below it (the original's 1 mm/s)."""
    max_acceleration: Annotated[tuple[float, float, float], FROM_A_LIST] = (100 / 3, 40 / 3, 20.0)
    """Largest change of (v_x, v_y, v_θ) in one step."""
    fault_thresholds: Annotated[tuple[float, float, float], FROM_A_LIST] = (250.0, 15.0, 15.0)
    """(ρ mm, |γ| °, |φ| °): a step whose ground truth exceeds any of them counts as a fault in %TFS (fitness)."""


class KickingParameters(SimulatorParameters):
    """In-walk kicking toward a goal with the biped gait (thesis ch. 6; docs/code-facts.md §8)."""

    noise: float = Field(0.01, ge=0, le=1)
    """Overall noise level NOISE in [0, 1]; it scales the actuation, ball and perception noise."""
    ball_start: Annotated[tuple[float, float], FROM_A_LIST] = (1500.0, 0.0)
    """Initial ball position (x, y) in mm."""
    goal_width: float = Field(1500.0, gt=0)
    """Distance between the goal posts (mm), centred on the goal line x = 0."""
    ball_friction: float = Field(750.0, ge=0)
    """Ball deceleration F_r (mm/s²): V_b ← √(V_b² − 2·F_r·V_b·Ts) every step."""
    contact_radius: float = Field(50.0, gt=0)
    """The robot kicks the ball when the robot–ball distance ρ is below this (mm)."""
    max_speed: Annotated[tuple[float, float, float], FROM_A_LIST] = (120.0, 70.0, 30.0)
    """Speed limits (v_x mm/s, v_y mm/s, v_θ °/s) of the gait."""
    robot_start: Annotated[tuple[float, float, float, float, float, float], FROM_A_LIST] = (
        400.0,
        2400.0,
        -1200.0,
        1200.0,
        -180.0,
        180.0,
    )
    """Box the robot's start pose is drawn from: x low, x high, y low, y high (mm), θ low, θ high (°)."""
    start_acceptance: Annotated[tuple[float, float, float, float], FROM_A_LIST] = (950.0, 1050.0, 90.0, 30.0)
    """A start pose is redrawn until ρ_low ≤ ρ ≤ ρ_high (mm), |φ| < φ_max and |γ| < γ_max (°)."""
    observation_limits: Annotated[tuple[float, float, float], FROM_A_LIST] = (800.0, 70.0, 90.0)
    """ρ, |γ|, |φ| bounds the perceived values are clipped to (the reward and the features read them clipped)."""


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
_BALL_MOTION = {
    "ball_speed": "ball speed (mm/s)",
    "ball_direction": "ball heading on the field (°)",
}


def _ball_depends(inputs: tuple[str, ...]) -> Dependencies:
    """The rolling ball: it moves by itself and is kicked by the robot's commands on contact."""
    return {name: _all(*_BALL_MOTION, *_POSES, *inputs) for name in _BALL_MOTION}


PUSHING = SimulatorInfo(
    name="differential_robot_pushing",
    description="differential robot pushing a ball into a goal on an 800 × 800 mm field",
    variables={
        "rho": "perceived robot–ball distance (mm; perception noise, clipped to the observation limits)",
        "gamma": "perceived ball bearing in the robot frame (°; noise, clipped)",
        "phi": "perceived robot–ball–target alignment angle (°; noise, clipped)",
        "omega": "perceived rotational speed (°/s; noise, clipped)",
        "speed": "current linear speed (mm/s)",
        "robot_x": "robot x (mm)",
        "robot_y": "robot y (mm)",
        "robot_theta": "robot heading (°)",
        "ball_x": "ball x (mm)",
        "ball_y": "ball y (mm)",
        "goal": "1 on the step the ball crosses the goal line between the posts",
        "goal_offset": "|x| distance of the goal-line crossing from the goal centre (mm)",
        **_BALL_MOTION,
        "true_rho": "robot–ball distance, ground truth (mm)",
        "true_gamma": "ball bearing in the robot frame, ground truth (°)",
        "true_phi": "robot–ball–target alignment angle, ground truth (°)",
        "true_omega": "current rotational speed, ground truth (°/s)",
    },
    inputs={"v_x": "requested linear speed (mm/s)", "d_omega": "rotational speed increment (°/s)"},
    parameters=PushingParameters,
    events=_all("goal", "goal_offset"),
    agrees_with={"field_size": "field"},
    kinematic_only=_all("contact_radius", "contact_angle"),
    depends={
        **_geometry_depends(("v_x", "omega")),
        "omega": _all("omega", "d_omega"),
        "speed": _all("speed", "v_x"),
        "goal": _all(*_POSES),
        "goal_offset": _all(*_POSES),
        **_ball_depends(("v_x", "omega")),
        **{f"true_{name}": _all(*_ROBOT_FRAME, "v_x", "omega") for name in _ROBOT_FRAME},
        "true_omega": _all("omega", "d_omega"),
    },
)

DRIBBLING = SimulatorInfo(
    name="biped_dribbling",
    description="biped robot dribbling a ball 6 m down the field (kinematic gait model)",
    variables={
        "rho": "perceived robot–ball distance (mm; perception noise)",
        "gamma": "perceived ball bearing in the robot frame (°; perception noise)",
        "phi": "perceived robot–ball–target alignment angle (°; perception noise)",
        "speed_x": "current forward speed (mm/s)",
        "speed_y": "current lateral speed (mm/s)",
        "speed_theta": "current turning speed (°/s)",
        "robot_x": "robot x (mm)",
        "robot_y": "robot y (mm)",
        "robot_theta": "robot heading (°)",
        "ball_x": "ball x (mm)",
        "ball_y": "ball y (mm)",
        **_BALL_MOTION,
        "true_rho": "robot–ball distance, ground truth (mm)",
        "true_gamma": "ball bearing in the robot frame, ground truth (°)",
        "true_phi": "robot–ball–target alignment angle, ground truth (°)",
        "perceived_ball_x": "ball x as perceived (mm; the success test of the original reads it)",
    },
    inputs={name: f"requested {name} velocity" for name in _OMNI_INPUTS},
    parameters=DribblingParameters,
    kinematic_only=_all("contact_radius"),
    indices=("fitness", "SFmax_pct", "TFS_pct"),
    depends={
        **_geometry_depends(_OMNI_INPUTS),
        "speed_x": _all("speed_x", "v_x"),
        "speed_y": _all("speed_y", "v_y"),
        "speed_theta": _all("speed_theta", "v_theta"),
        **_ball_depends(_OMNI_INPUTS),
        **{f"true_{name}": _all(*_ROBOT_FRAME, *_OMNI_INPUTS) for name in _ROBOT_FRAME},
        "perceived_ball_x": _all(*_POSES, *_OMNI_INPUTS),
    },
)

KICKING = SimulatorInfo(
    name="biped_kicking",
    description="biped robot walking to the ball and kicking it in-walk toward the goal",
    variables={
        **{key: DRIBBLING.variables[key] for key in (*_ROBOT_FRAME, *_POSES)},
        "ball_speed": "ball speed (mm/s)",
        "goal": "1 when the ball is past the goal line (x ≤ 0) with |y| below the goal width",
        "shot_reward": "shaping term while the ball is in the shoot zone in front of the goal",
        "ball_direction": "ball heading on the field (°)",
        "speed_x": "current forward speed (mm/s)",
        "speed_y": "current lateral speed (mm/s)",
        "speed_theta": "current turning speed (°/s)",
        "ball_state": "0 at rest before any kick, 1 speeding up (kicked), 2 slowing down, 3 stopped after it moved",
        "request_executed": "1 if the step executed the requested velocity (the ball was at rest, state 0, when it "
        "began); 0 while the robot is held still for the rolling ball",
    },
    inputs={name: f"requested {name} velocity" for name in _OMNI_INPUTS},
    parameters=KickingParameters,
    events=_all("goal", "shot_reward"),
    kinematic_only=_all("contact_radius"),
    depends={
        **_geometry_depends(_OMNI_INPUTS, ("ball_speed", "ball_direction")),
        "ball_speed": _all("ball_speed", "ball_direction", *_POSES, *_OMNI_INPUTS),
        "ball_direction": _all("ball_speed", "ball_direction", *_POSES, *_OMNI_INPUTS),
        "goal": _all(*_POSES, "ball_speed", "ball_direction"),
        "shot_reward": _all(*_POSES, "ball_speed", "ball_direction"),
        "speed_x": _all("speed_x", "v_x", "ball_state"),
        "speed_y": _all("speed_y", "v_y", "ball_state"),
        "speed_theta": _all("speed_theta", "v_theta", "ball_state"),
        "ball_state": _all("ball_state", "ball_speed", "ball_direction", *_POSES, *_OMNI_INPUTS),
        "request_executed": _all("ball_state"),
    },
)

SIMULATORS: dict[str, SimulatorInfo] = {sim.name: sim for sim in (PUSHING, DRIBBLING, KICKING)}
