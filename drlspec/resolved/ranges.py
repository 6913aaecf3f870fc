"""The range of every quantity in a problem's vector, declared or derived.

State variables and derived quantities declare their ranges. A kinematic chain's tool
position does not: its bounds follow from the joint ranges. They are computed here by
interval arithmetic over the Denavit–Hartenberg product, intersected with the arm's reach
(the sum of its link lengths around the base): both always enclose every reachable position.
"""

from __future__ import annotations

import math
from itertools import product

from drlspec.spec.models import Spec
from drlspec.spec.problem import DHJoint, KinematicChainDynamics

Interval = tuple[float, float]
Matrix = list[list[Interval]]


def variable_ranges(spec: Spec) -> dict[str, Interval]:
    """Declared ranges of state and derived quantities, and derived bounds of tool outputs."""
    ranges = {name: var.range for name, var in spec.state.items()}
    if isinstance(spec.dynamics, KinematicChainDynamics):
        ranges |= tool_ranges(spec.dynamics, ranges)
    return ranges | {name: derived.range for name, derived in spec.derived.items()}


def tool_ranges(chain: KinematicChainDynamics, joint_ranges: dict[str, Interval]) -> dict[str, Interval]:
    """Bounds of the tool outputs over every joint configuration within ``joint_ranges``."""
    transform = _identity()
    for axis in range(3):
        transform[axis][3] = _point(float(chain.base[axis]))
    for joint in chain.joints:
        transform = _multiply(transform, _joint_matrix(joint, joint_ranges))
    reach = sum(_link_length(joint, joint_ranges) for joint in chain.joints)
    bounds = {}
    for axis, name in enumerate(chain.tool):
        low, high = transform[axis][3]
        centre = float(chain.base[axis])
        bounds[name] = (max(low, centre - reach), min(high, centre + reach))
    return bounds


def _link_length(joint: DHJoint, joint_ranges: dict[str, Interval]) -> float:
    """The longest translation one row can contribute: rotations keep lengths (the reach bound)."""
    offset = abs(float(joint.d))
    if joint.type == "prismatic" and joint.variable is not None:
        offset = max(abs(bound) for bound in joint_ranges[joint.variable])
    return math.hypot(float(joint.a), offset)


def _point(value: float) -> Interval:
    return (value, value)


def _snap(value: float) -> float:
    """Round-off of a constant angle's cosine/sine snapped to exact 0/±1 (as the kinematics do)."""
    return float(round(value)) if abs(value - round(value)) < 1e-12 else value


def _cos_sin(angle: Interval) -> tuple[Interval, Interval]:
    """Enclosures of cos and sin over an angle interval (exact at the extremes)."""
    low, high = angle
    if low == high:
        return _point(_snap(math.cos(low))), _point(_snap(math.sin(low)))
    return _trig(math.cos, low, high, 0.0), _trig(math.sin, low, high, math.pi / 2)


def _trig(function: object, low: float, high: float, peak: float) -> Interval:
    """Range of cos (``peak`` 0) or sin (``peak`` π/2) over [low, high]: endpoints and inner extrema."""
    assert callable(function)
    values = [function(low), function(high)]
    first = math.ceil((low - peak) / math.pi)
    for k in range(first, first + 3):
        extremum = peak + k * math.pi
        if low <= extremum <= high:
            values.append(1.0 if k % 2 == 0 else -1.0)
    if high - low >= 2 * math.pi:
        values += [1.0, -1.0]
    return min(values), max(values)


def _times(a: Interval, b: Interval) -> Interval:
    if a == (0.0, 0.0) or b == (0.0, 0.0):
        return (0.0, 0.0)
    corners = [x * y for x, y in product(a, b)]
    return min(corners), max(corners)


def _plus(a: Interval, b: Interval) -> Interval:
    return a[0] + b[0], a[1] + b[1]


def _neg(a: Interval) -> Interval:
    return -a[1], -a[0]


def _identity() -> Matrix:
    return [[_point(1.0 if row == col else 0.0) for col in range(4)] for row in range(4)]


def _multiply(left: Matrix, right: Matrix) -> Matrix:
    result = []
    for row in range(4):
        entries = []
        for col in range(4):
            total = _point(0.0)
            for k in range(4):
                total = _plus(total, _times(left[row][k], right[k][col]))
            entries.append(total)
        result.append(entries)
    return result


def _joint_matrix(joint: DHJoint, joint_ranges: dict[str, Interval]) -> Matrix:
    """``Rz(theta)·Tz(d)·Tx(a)·Rx(alpha)`` with the joint variable as an interval."""
    variable = joint_ranges[joint.variable] if joint.variable is not None else None
    theta = variable if joint.type == "revolute" and variable else _point(float(joint.theta))
    d = variable if joint.type == "prismatic" and variable else _point(float(joint.d))
    (ct, st), (ca, sa) = _cos_sin(theta), _cos_sin(_point(float(joint.alpha)))
    a = _point(float(joint.a))
    zero, one = _point(0.0), _point(1.0)
    return [
        [ct, _neg(_times(st, ca)), _times(st, sa), _times(a, ct)],
        [st, _times(ct, ca), _neg(_times(ct, sa)), _times(a, st)],
        [zero, sa, ca, d],
        [zero, zero, zero, one],
    ]
