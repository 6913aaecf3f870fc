"""A pymunk contact world of one robot and one ball, shared by the pymunk robot-soccer worlds.

The robot is a kinematic body (its motors set its velocity; the ball cannot push it back)
whose outline is a union of convex polygons in its own frame (x forward, mm). The ball is
a dynamic circle that never spins about the vertical axis (a rolling ball's spin follows its
velocity) and loses speed at a constant rate, the rolling friction F_r (mm/s²) of the
kinematic worlds. Contact is by collision only: the ball moves when the robot's outline
hits it, along the contact normal, with the shapes' restitution.

Each :meth:`ContactSpace.advance` starts from the poses and velocities it is given and
drops any contact the solver cached from earlier calls, so a step is a function of the
state vector alone (and pymunk is deterministic for the same inputs and call order).
Units: mm, s, degrees at the interface; radians inside pymunk.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pymunk

from drlspec.envs.simulators._geometry import PERCEPTION_SCALE, jit

Polygon = tuple[tuple[float, float], ...]
Command = tuple[float, float, float]
"""A robot-frame velocity command: (v_x mm/s, v_y mm/s, v_θ °/s)."""

CLEARANCE = 5.0
"""Extra gap (mm) the broad phase keeps before it lets a step skip the engine."""


@dataclass(frozen=True)
class RobotOutline:
    """The robot's footprint: convex polygons in the robot frame (mm) and its contact properties."""

    polygons: tuple[Polygon, ...]
    elasticity: float
    """Restitution of a ball–robot impact (the ball's own elasticity is 1)."""
    friction: float = 0.3


@dataclass(frozen=True)
class BallModel:
    """The ball: radius (mm), mass (g) and its rolling friction F_r (mm/s²)."""

    radius: float
    mass: float
    rolling_friction: float


@dataclass(frozen=True)
class Motion:
    """Where a step left robot and ball, and whether they touched."""

    robot_x: float
    robot_y: float
    robot_theta: float
    ball_x: float
    ball_y: float
    ball_speed: float
    ball_direction: float
    touched: bool


class ContactSpace:
    """One robot body and one ball body in a gravity-free pymunk space (top view of the field)."""

    def __init__(self, outline: RobotOutline, ball: BallModel, substeps: int) -> None:
        self.outline, self.ball_model, self.substeps = outline, ball, substeps
        self.reach = max(math.hypot(x, y) for vertices in outline.polygons for x, y in vertices)
        self._touched = False
        self._build()

    def _build(self) -> None:
        """A new pymunk space with the robot and the ball.

        Built afresh for every step that needs the engine: a space keeps history (its spatial
        index, cached arbiters) that can change a later step's result by ~1e-3, and one space
        is shared by every env made from a generated module, so reusing it would make a step
        depend on what other envs did before (PettingZoo's seed test caught this).
        """
        outline, ball = self.outline, self.ball_model
        self.space = pymunk.Space()
        self.robot = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        robot_shapes = [pymunk.Poly(self.robot, list(vertices)) for vertices in outline.polygons]
        for shape in robot_shapes:
            shape.elasticity, shape.friction = outline.elasticity, outline.friction
        self.ball = pymunk.Body(ball.mass, math.inf)
        self.ball_shape = pymunk.Circle(self.ball, ball.radius)
        self.ball_shape.elasticity, self.ball_shape.friction = 1.0, outline.friction
        self.space.add(self.robot, *robot_shapes, self.ball, self.ball_shape)
        self.space.on_collision(begin=self._on_contact)

    def _on_contact(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        self._touched = True

    def _place(self, robot: tuple[float, float, float], ball: tuple[float, float, float, float]) -> None:
        """Put both bodies, in a fresh space, where the state vector says."""
        self._build()
        x, y, theta = robot
        self.robot.position, self.robot.angle = (x, y), math.radians(theta)
        bx, by, speed, direction = ball
        self.ball.position = (bx, by)
        heading = math.radians(direction)
        self.ball.velocity = (speed * math.cos(heading), speed * math.sin(heading))
        self.space.reindex_shapes_for_body(self.robot)
        self.space.reindex_shapes_for_body(self.ball)

    def _roll(self, dt: float) -> None:
        """Rolling friction: the ball's speed drops by F_r·dt, never below 0."""
        vx, vy = self.ball.velocity
        self.ball.velocity = rolled(vx, vy, self.ball_model.rolling_friction * dt)

    def advance(
        self,
        robot: tuple[float, float, float],
        ball: tuple[float, float, float, float],
        command: Command,
        dt: float,
    ) -> Motion:
        """Move for ``dt`` seconds with the robot-frame command (v_x mm/s, v_y mm/s, v_θ °/s).

        ``robot`` is (x, y, θ°) and ``ball`` (x, y, speed, direction°). The command is held over
        the step while the velocity follows the robot's heading (a unicycle / omnidirectional gait).
        """
        if self._apart(robot, ball, command, dt):
            (rx, ry), (bx, by, vx, vy) = self._coast(robot, ball, command, dt)
            touched = False
        else:
            (rx, ry), (bx, by, vx, vy) = self._collide(robot, ball, command, dt)
            touched = self._touched
        speed = math.hypot(vx, vy)
        direction = math.degrees(math.atan2(vy, vx)) if speed > 0.0 else ball[3]
        return Motion(rx, ry, robot[2] + command[2] * dt, bx, by, speed, direction, touched)

    def _apart(
        self, robot: tuple[float, float, float], ball: tuple[float, float, float, float], command: Command, dt: float
    ) -> bool:
        """True if robot and ball cannot touch within ``dt`` (the broad phase: then no physics is needed)."""
        reach = self.reach + self.ball_model.radius + (abs(command[0]) + abs(command[1]) + ball[2]) * dt
        return math.hypot(ball[0] - robot[0], ball[1] - robot[1]) > reach + CLEARANCE

    def _collide(
        self, robot: tuple[float, float, float], ball: tuple[float, float, float, float], command: Command, dt: float
    ) -> tuple[tuple[float, float], tuple[float, float, float, float]]:
        """Robot and ball positions and the ball's velocity after ``dt`` of pymunk physics."""
        self._place(robot, ball)
        self._touched = False
        forward, lateral, turn = command
        angle, spin, h = math.radians(robot[2]), math.radians(turn), dt / self.substeps
        self.robot.angular_velocity = spin
        for k in range(self.substeps):
            if k == 0 or spin != 0.0:  # the velocity follows the heading, which pymunk turns by spin·h
                c, s = math.cos(angle), math.sin(angle)
                self.robot.velocity = (forward * c - lateral * s, forward * s + lateral * c)
            self.space.step(h)
            angle += spin * h
            self._roll(h)
        (rx, ry), (bx, by), (vx, vy) = self.robot.position, self.ball.position, self.ball.velocity
        return (rx, ry), (bx, by, vx, vy)

    def _coast(
        self, robot: tuple[float, float, float], ball: tuple[float, float, float, float], command: Command, dt: float
    ) -> tuple[tuple[float, float], tuple[float, float, float, float]]:
        """The same substeps as :meth:`_collide` for bodies that cannot touch, without the engine.

        Both bodies are integrated as pymunk integrates them (position += velocity·h, then the
        rolling friction), so whether a step needed the engine does not change its result.
        """
        h = dt / self.substeps
        slowdown = self.ball_model.rolling_friction * h
        rx, ry, bx, by, vx, vy = coast(*robot, *ball, *command, h, self.substeps, slowdown)
        return (rx, ry), (bx, by, vx, vy)


@jit
def coast(
    rx: float,
    ry: float,
    theta: float,
    bx: float,
    by: float,
    speed: float,
    direction: float,
    forward: float,
    lateral: float,
    turn: float,
    h: float,
    n: int,
    slowdown: float,
) -> tuple[float, float, float, float, float, float]:
    """Robot (x, y) and ball (x, y, vx, vy) after ``n`` substeps of ``h`` s without contact (compiled).

    Scalar arguments only: numba's dispatcher types tuples (and generators) slowly.
    """
    angle, spin = math.radians(theta), math.radians(turn)
    vx, vy = speed * math.cos(math.radians(direction)), speed * math.sin(math.radians(direction))
    for _ in range(n):
        c, s = math.cos(angle), math.sin(angle)
        rx, ry, angle = rx + (forward * c - lateral * s) * h, ry + (forward * s + lateral * c) * h, angle + spin * h
        bx, by = bx + vx * h, by + vy * h
        vx, vy = rolled(vx, vy, slowdown)
    return rx, ry, bx, by, vx, vy


@jit
def rolled(vx: float, vy: float, slowdown: float) -> tuple[float, float]:
    """The velocity (vx, vy) with its speed reduced by ``slowdown`` (rolling friction), never reversed."""
    speed = math.hypot(vx, vy)
    slowed = speed - slowdown
    return (vx * slowed / speed, vy * slowed / speed) if slowed > 0.0 else (0.0, 0.0)


@jit
def perception(u: float, noise: float) -> float:
    """The perception factor U(1 − p, 1 + p), p = noise · 0.0025, from one U(0, 1) draw ``u``.

    The arithmetic of :func:`._geometry.perception_factor`, with the draw made by the caller.
    """
    spread = noise * PERCEPTION_SCALE
    return u * 2.0 * spread - spread + 1.0


def mirrored(polygon: Polygon) -> Polygon:
    """The polygon reflected across the robot's x axis (vertex order kept counter-clockwise)."""
    return tuple((x, -y) for x, y in reversed(polygon))
