"""Goal capture (ours): near the goal, the goal attraction dominates the hazard field.

Pure: no rclpy. Within the capture radius, where the straight path to the goal is clear of
hazard points (:func:`line_of_sight_weight`), the hazard field is limited so that the
distance to the goal strictly decreases (:func:`goal_capture`). See docs/design.md.
"""
from __future__ import annotations

import math
from typing import Sequence


def smoothstep(t: float) -> float:
    """``3t^2 - 2t^3`` on [0, 1], clamped outside."""
    t = min(1.0, max(0.0, t))
    return t * t * (3.0 - 2.0 * t)


GOAL_DOMINANCE = 0.5   # ours: inside the capture radius the hazard field opposes <= 0.5 |U_s'|
GOAL_HAZARD_RATIO = 2.0  # ours: ... and its size is <= 2 (d / radius) |U_s'| (the rover stays
#                          within atan(2 / (1 - 0.5)) = 76 deg of the goal direction, less nearer)


CAPTURE_CLEAR_M = (0.45, 0.7)  # ours: the goal capture acts fully once the straight path to the
#                                goal passes >= 0.7 m from every hazard point, not at all < 0.45 m


def segment_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    """Distance from P to the segment AB."""
    dx, dy = bx - ax, by - ay
    n2 = dx * dx + dy * dy
    t = 0.0 if n2 == 0.0 else min(1.0, max(0.0, ((px - ax) * dx + (py - ay) * dy) / n2))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


CAPTURE_GOAL_SCALE_M = 1.0   # ours: a hazard point nearer the goal than this blocks the line of
#                              sight only within a cone: its clearances scale with its distance
#                              from the goal (issue 17: a point just before the goal blocked
#                              every approach, and the rover orbited the goal)


def line_of_sight_weight(x_m: float, y_m: float, goal_x_m: float, goal_y_m: float,
                         points: Sequence[tuple[float, float]], *,
                         clear_m: tuple[float, float] = CAPTURE_CLEAR_M,
                         goal_scale_m: float = CAPTURE_GOAL_SCALE_M) -> float:
    """Ours: the line-of-sight weight of the goal capture.

    1 when the straight path to the goal keeps ``clear_m[1]`` from every hazard point,
    0 when it passes within ``clear_m[0]`` of one (smoothstep between; 1 with no points).
    A point at ``c < goal_scale_m`` from the goal uses clearances scaled by ``c /
    goal_scale_m``: every path to the goal ends within c of it, so fixed clearances would
    block every approach; scaled, it blocks the approaches within about 27-44 degrees of
    the direction from the goal to the point, and none from the other side of the goal.
    """
    w = 1.0
    for px, py in points:
        k = 1.0 if goal_scale_m <= 0.0 else min(1.0, math.hypot(px - goal_x_m, py - goal_y_m)
                                                 / goal_scale_m)
        lo, hi = clear_m[0] * k, clear_m[1] * k
        if hi <= 0.0:
            continue   # a point on the goal: the capture itself bounds its field there
        d = segment_distance(px, py, x_m, y_m, goal_x_m, goal_y_m)
        w = min(w, smoothstep((d - lo) / (hi - lo)))
    return w


def goal_capture(h_x: float, h_y: float, goal_dx: float, goal_dy: float, steer_mps: float, *,
                 radius_m: float, dominance: float = GOAL_DOMINANCE,
                 ratio: float = GOAL_HAZARD_RATIO, weight: float = 1.0) -> tuple[float, float]:
    """Ours: near the goal, the goal attraction dominates the hazard field.

    ``(goal_dx, goal_dy)`` is the vector to the goal (length d) and ``steer_mps`` the size of
    the steering field there. For ``d <= radius_m`` the hazard field is first scaled down to a
    size of at most ``ratio * (d / radius_m) * steer_mps``, then its component along the goal
    direction is
    raised to at least ``-dominance * steer_mps``. So the distance to the goal decreases at
    every point inside the radius (no local minimum, no orbit), while the hazard still
    deflects the path sideways. Between ``radius_m`` and ``2 radius_m`` the limited field
    blends into the full one (smoothstep); beyond, and for ``radius_m == 0``, it is unchanged.
    ``weight`` in [0, 1] (the line of sight to the goal, :func:`line_of_sight_weight`) scales
    the limiting: 0 leaves the full field, so a region between the rover and the goal is
    still skirted.
    """
    d = math.hypot(goal_dx, goal_dy)
    if radius_m <= 0.0 or d == 0.0 or d >= 2.0 * radius_m or weight <= 0.0:
        return h_x, h_y
    cx, cy = h_x, h_y
    size = math.hypot(cx, cy)
    cap = ratio * min(1.0, d / radius_m) * steer_mps   # tighter toward the goal: no orbiting
    if size > cap:
        k = cap / size
        cx, cy = cx * k, cy * k
    ux, uy = goal_dx / d, goal_dy / d
    along = cx * ux + cy * uy
    floor = -dominance * steer_mps
    if along < floor:
        cx, cy = cx + (floor - along) * ux, cy + (floor - along) * uy
    w = (1.0 - smoothstep((d - radius_m) / radius_m)) * min(1.0, weight)
    return w * cx + (1.0 - w) * h_x, w * cy + (1.0 - w) * h_y
