"""Denavit–Hartenberg kinematic chains, compiled with casadi.

Used by the validator (structural Jacobian: which joints can move the tool) and by the
generator (a casadi ``Function`` for the forward kinematics of a SCARA-like arm).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import casadi

from drlspec.spec.problem import DHJoint, KinematicChainDynamics


def _cos_sin(angle: Any) -> tuple[Any, Any]:
    """cos and sin of a symbol, or of a constant with round-off snapped to exact 0/±1.

    Snapping keeps ``sin(π)`` a structural zero, so the Jacobian's sparsity tells the truth.
    """
    if isinstance(angle, casadi.SX):
        return casadi.cos(angle), casadi.sin(angle)
    cos, sin = (float(round(v)) if abs(v - round(v)) < 1e-12 else v for v in (math.cos(angle), math.sin(angle)))
    return cos, sin


def _dh_matrix(theta: Any, d: Any, a: Any, alpha: Any) -> Any:
    """``Rz(theta)·Tz(d)·Tx(a)·Rx(alpha)`` as a 4×4 casadi matrix."""
    (ct, st), (ca, sa) = _cos_sin(theta), _cos_sin(alpha)
    return casadi.vertcat(
        casadi.horzcat(ct, -st * ca, st * sa, a * ct),
        casadi.horzcat(st, ct * ca, -ct * sa, a * st),
        casadi.horzcat(0, sa, ca, d),
        casadi.horzcat(0, 0, 0, 1),
    )


def _joint_matrix(joint: DHJoint, symbol: Any) -> Any:
    theta = symbol if joint.type == "revolute" else joint.theta
    d = symbol if joint.type == "prismatic" else joint.d
    return _dh_matrix(theta, d, joint.a, joint.alpha)


def joint_variables(chain: KinematicChainDynamics) -> list[str]:
    """The joint variable names, base to tool."""
    return [joint.variable for joint in chain.joints if joint.variable is not None]


def tool_position(chain: KinematicChainDynamics) -> tuple[Any, Any]:
    """``(q, p)``: the joint symbols (SX column) and the tool position (SX 3-vector)."""
    names = joint_variables(chain)
    q = casadi.SX.sym("q", len(names))
    transform = casadi.SX.eye(4)
    transform[0:3, 3] = casadi.DM(list(chain.base))
    index = 0
    for joint in chain.joints:
        symbol = None
        if joint.variable is not None:
            symbol = q[index]
            index += 1
        transform = casadi.mtimes(transform, _joint_matrix(joint, symbol))
    return q, casadi.simplify(transform[0:3, 3])


def forward_kinematics(chain: KinematicChainDynamics) -> casadi.Function:
    """A casadi function ``fk(q) -> [x, y, z]`` of the tool position."""
    q, position = tool_position(chain)
    return casadi.Function("forward_kinematics", [q], [position], ["q"], ["tool"])


def tool_dependence(chain: KinematicChainDynamics) -> dict[str, frozenset[str]]:
    """For each tool output, the joints whose column of the Jacobian is structurally non-zero."""
    q, position = tool_position(chain)
    sparsity = casadi.jacobian(position, q).sparsity()
    names = joint_variables(chain)
    depends: dict[str, set[str]] = {name: set() for name in chain.tool}
    for row, col in zip(*sparsity.get_triplet(), strict=True):
        depends[chain.tool[row]].add(names[col])
    return {name: frozenset(joints) for name, joints in depends.items()}


def evaluate_tool(chain: KinematicChainDynamics, q: Sequence[float]) -> list[float]:
    """The numeric tool position at joint values ``q`` (for tests and explanations)."""
    return [float(v) for v in forward_kinematics(chain)(casadi.DM(list(q))).full().ravel()]
