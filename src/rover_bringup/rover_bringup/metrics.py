"""Run metrics from trajectory rows, judged on the true state (pure core: no rclpy).

The headless runner and the launcher's monitor build the same rows
(``headless.make_row``), so both summarise a run with :func:`summarize`. Ground truth
is used here only, never in the estimators.

**Success** (issue 8; every threshold is ours) means all of:

* the true final distance to the goal is <= ``goal_tolerance_m + SUCCESS_MARGIN_M``;
* no detection onset on normal ground (a false detection);
* the true penetration into every rough region is <= ``MAX_PENETRATION_M``;
* every region the rover entered (its centre more than ``ENTRY_DEPTH_M`` inside the
  edge) was detected within ``DETECTION_DEADLINE_S`` of the entry.

"Goal reached" (``goal_reached``) stays what the rover itself knows: the guidance said so
from the SLAM estimate and its covariance (a certain claim, ``Velocity.goal_status`` 1 at the
hold; ``rover_guidance.goal_claim``). It is reported, and it is not success. A hold with
status 3 is ``goal_claim: 'uncertain'``: never a claim. A **false claim** (issue 17) is
"goal reached" with the true final distance above ``goal_tolerance_m + SUCCESS_MARGIN_M``.
Re-localisation detours (status 2) are counted (``relocalisations``) and timed.

**Consistency.** The pose NEES of a row is ``e^T P^-1 e`` with the true error
``e = (x, y, psi)_est - (x, y, psi)_true`` (heading wrapped) and the SLAM pose covariance P;
it is chi^2 with 3 dof for a consistent filter. A run reports its time-averaged NEES and
whether it lies inside the 95 % interval of one chi^2(3) draw, which is conservative,
because successive samples are correlated. A campaign of M runs checks the mean of the
run averages against chi^2(3M)/M (:func:`nees_band`).

**Calibration** (issue 17). A run also reports whether its true final position lies inside
the final estimate's 95 % position ellipse (2-dof NEES <= chi^2_2(0.95) = 5.99,
:func:`position_nees`) and the 95 % position radius (:func:`radius95_m`). For a consistent
filter the fraction of runs inside is 95 %; a campaign of M runs reports it with its
binomial band (:func:`calibration_band`).
"""
from __future__ import annotations

import math
import statistics
from typing import Any, Final, Mapping, Sequence

from rover_common.run_end import longest_without_progress_s
from rover_guidance.goal_claim import CHI2_2_95, GoalStatus, radius95_m

SUCCESS_MARGIN_M: Final[float] = 0.05      # ours (issue 8): true final distance <= tol + this
MAX_PENETRATION_M: Final[float] = 0.15     # ours (issue 8)
DETECTION_DEADLINE_S: Final[float] = 2.0   # ours (issue 8)
ENTRY_DEPTH_M: Final[float] = 0.02         # ours: a region counts as entered this deep
EARLY_DETECTION_S: Final[float] = 1.0      # ours: a detection this long before the centre
#                                            crosses the edge (a track touched first) counts
LANDMARK_MATCH_M: Final[float] = 0.5       # ours: a mapped landmark further from every true
#                                            one than this is spurious
OPEN_GROUND_GOAL_M: Final[float] = 2.0     # ours: "open ground" for the cruise speed: this far
OPEN_GROUND_EDGE_M: Final[float] = 1.0     # from the goal and from every region edge


def nees_band(dof: int, samples: int, confidence: float = 0.95) -> tuple[float, float]:
    """Two-sided ``confidence`` interval of the mean of ``samples`` chi^2(``dof``) draws."""
    from scipy.stats import chi2  # here, not at import: scipy.stats takes about 1 s to import
    lo = (1.0 - confidence) / 2.0
    n = dof * samples
    return float(chi2.ppf(lo, n)) / samples, float(chi2.ppf(1.0 - lo, n)) / samples


def calibration_band(runs: int, p: float = 0.95,
                     confidence: float = 0.95) -> tuple[float, float]:
    """Two-sided ``confidence`` interval of the inside-fraction of ``runs`` Bernoulli(p) runs."""
    from scipy.stats import binom
    lo = (1.0 - confidence) / 2.0
    return float(binom.ppf(lo, runs, p)) / runs, float(binom.ppf(1.0 - lo, runs, p)) / runs


def pose_nees(row: Mapping[str, float]) -> float | None:
    """NEES of the row's SLAM pose against the true pose; None if P is not positive definite."""
    ex = row['x_est_m'] - row['x_m']
    ey = row['y_est_m'] - row['y_m']
    ep = math.remainder(row['psi_est_rad'] - row['psi_rad'], 2.0 * math.pi)
    a, b, c = row['p_xx'], row['p_xy'], row['p_xpsi']
    d, e, f = row['p_yy'], row['p_ypsi'], row['p_psipsi']
    # inverse of the symmetric 3x3 [[a b c] [b d e] [c e f]] by cofactors
    c00, c01, c02 = d * f - e * e, c * e - b * f, b * e - c * d
    det = a * c00 + b * c01 + c * c02
    if not det > 0.0 or not a > 0.0 or not a * d - b * b > 0.0:
        return None
    c11, c12, c22 = a * f - c * c, b * c - a * e, a * d - b * b
    q = (ex * (c00 * ex + c01 * ey + c02 * ep) + ey * (c01 * ex + c11 * ey + c12 * ep)
         + ep * (c02 * ex + c12 * ey + c22 * ep))
    return q / det


def position_nees(row: Mapping[str, float]) -> float | None:
    """2-dof NEES ``e^T P_xy^-1 e`` of the row's position; None if P_xy is not positive definite.

    The true position lies inside the estimate's 95 % ellipse iff this is <= ``CHI2_2_95``.
    """
    ex, ey = row['x_est_m'] - row['x_m'], row['y_est_m'] - row['y_m']
    a, b, d = row['p_xx'], row['p_xy'], row['p_yy']
    det = a * d - b * b
    if not (a > 0.0 and det > 0.0):
        return None
    return (d * ex * ex - 2.0 * b * ex * ey + a * ey * ey) / det


def landmark_duplicates(mapped: Sequence[tuple[float, float]],
                        true_xy: Sequence[tuple[float, float]]) -> tuple[int, int]:
    """(duplicates, matched): mapped landmarks beyond one per true landmark, and true ones matched.

    Each mapped landmark is given to its nearest true landmark when that one is within
    ``LANDMARK_MATCH_M``; a mapped landmark with none is spurious and counts as a duplicate.
    """
    claimed: set[int] = set()
    for mx, my in mapped:
        if not true_xy:
            break
        j = min(range(len(true_xy)),
                key=lambda i: math.hypot(mx - true_xy[i][0], my - true_xy[i][1]))
        if math.hypot(mx - true_xy[j][0], my - true_xy[j][1]) <= LANDMARK_MATCH_M:
            claimed.add(j)
    return len(mapped) - len(claimed), len(claimed)


def scoring_context(values: Mapping[str, Mapping[str, Any]],
                    cores: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Return what :func:`summarize` needs besides the rows, from every node's resolved values.

    The headless runner and the launcher score a run with the same context. ``cores``: the
    steppers already built from ``values`` (graph node name -> stepper), if any; only their
    fixed configuration is read.
    """
    from rover_common import graph
    from rover_sim.settings import apply_scenario

    def core(name: str) -> Any:
        return cores[name] if cores is not None else graph.NODES[name].build_stepper(values[name])
    scenario = apply_scenario(values['simulator'])[1]
    sim, sensor = core('simulator'), core('range_bearing_sensor')
    guidance = core('potential_guidance')
    config = guidance.guidance.config
    return {'sim': sim.core, 'goal': (config.goal_x_m, config.goal_y_m),
            'tolerance_m': config.goal_tolerance_m,
            'scenario': scenario.name if scenario is not None else 'params',
            'seed': sim.seed, 'mode': config.mode.value,
            'landmarks_true': len(sensor.sensor.landmarks), 'sensor': sensor.sensor}


def summarize(rows: Sequence[Mapping[str, float]], *, sim: Any, goal: tuple[float, float],
              tolerance_m: float, scenario: str, seed: int, mode: str, landmarks_true: int,
              wall_s: float, sensor: Any = None,
              final_landmarks: Sequence[tuple[float, float]] | None = None,
              end_reason: str | None = None) -> dict[str, Any]:
    """Run summary from trajectory rows.

    ``sim`` is the simulator core (terrain and geometry), ``sensor`` the range/bearing core
    (which landmarks the rover saw), ``final_landmarks`` the last published map,
    ``end_reason`` how the run ended (``rover_common.run_end.RunEnd.reason``; None: not told).
    """
    field_ = sim.dynamics.field
    regions = field_.regions
    b = sim.dynamics.rover.half_gauge_b_m
    dt = sim.dt_s
    onsets: list[dict[str, Any]] = []
    was = False
    goal_t = None
    claim: str | None = None          # 'reached' (a certain claim) or 'uncertain', at the hold
    claim_r95: float | None = None
    reloc_steps = reloc_count = 0
    was_reloc = False
    time_in_rough = 0.0
    max_depth = 0.0
    sq_pos = sq_yaw = 0.0
    entry_t: list[float | None] = [None] * len(regions)
    depth_by_region = [0.0] * len(regions)
    det_times: list[float] = []
    nees_sum, nees_n = 0.0, 0
    seen: set[int] = set()
    open_speeds: list[float] = []
    for r in rows:
        x, y, psi = r['x_m'], r['y_m'], r['psi_rad']
        det = r['detected'] > 0.5
        rough = field_.roughness(x, y)
        if det:
            det_times.append(r['t_s'])
        if det and not was:
            nx, ny = -math.sin(psi) * b, math.cos(psi) * b
            touching = max(rough, field_.roughness(x + nx, y + ny),
                           field_.roughness(x - nx, y - ny))
            onsets.append({'t_s': r['t_s'], 'x_m': x, 'y_m': y,
                           'on_rough_ground': bool(touching >= 0.05)})
        was = det
        if rough >= 0.5:
            time_in_rough += dt
        edge = math.inf
        for i, reg in enumerate(regions):
            depth = reg.radius_m - math.hypot(x - reg.x_m, y - reg.y_m)
            edge = min(edge, -depth)
            max_depth = max(max_depth, depth)
            depth_by_region[i] = max(depth_by_region[i], depth)
            if entry_t[i] is None and depth > ENTRY_DEPTH_M:
                entry_t[i] = r['t_s']
        ex, ey = r['x_est_m'] - x, r['y_est_m'] - y
        eyaw = math.atan2(math.sin(r['psi_est_rad'] - psi), math.cos(r['psi_est_rad'] - psi))
        sq_pos += ex * ex + ey * ey
        sq_yaw += eyaw * eyaw
        if 'p_xx' in r:
            q = pose_nees(r)
            if q is not None:
                nees_sum += q
                nees_n += 1
        if sensor is not None:
            seen.update(sensor.visible(x, y, psi))
        if (not det and edge > OPEN_GROUND_EDGE_M and r['t_s'] > 10.0
                and math.hypot(x - goal[0], y - goal[1]) > OPEN_GROUND_GOAL_M):
            open_speeds.append(abs(r['v_mps']))
        status = int(r.get('goal_status', 0.0))
        if status == GoalStatus.RELOCALISING:
            reloc_steps += 1
            reloc_count += not was_reloc
        was_reloc = status == GoalStatus.RELOCALISING
        if goal_t is None and r['v_x_mps'] == 0.0 and r['v_y_mps'] == 0.0:
            goal_t = r['t_s']
            claim = 'uncertain' if status == GoalStatus.UNCERTAIN else 'reached'
            claim_r95 = radius95_m(r['p_xx'], r['p_xy'], r['p_yy']) if 'p_xx' in r else None
    # Avoidance time (cf. Fig. 6(c)): from the first detection until the rover has passed the
    # region it detected, i.e. its progress along the start->goal line is beyond that disc.
    avoid_t = None
    if onsets and regions and rows:
        sx, sy = rows[0]['x_m'], rows[0]['y_m']
        ux, uy = goal[0] - sx, goal[1] - sy
        norm = math.hypot(ux, uy) or 1.0
        ux, uy = ux / norm, uy / norm
        o = onsets[0]
        reg = min(regions, key=lambda r: math.hypot(o['x_m'] - r.x_m, o['y_m'] - r.y_m))
        beyond = (reg.x_m - sx) * ux + (reg.y_m - sy) * uy + reg.radius_m
        for r in rows:
            if r['t_s'] >= o['t_s'] and (r['x_m'] - sx) * ux + (r['y_m'] - sy) * uy > beyond:
                avoid_t = r['t_s'] - o['t_s']
                break
    # Detection latency of each entered region.
    entered = []
    for i, t_in in enumerate(entry_t):
        if t_in is None:
            continue
        later = [t for t in det_times if t >= t_in - EARLY_DETECTION_S]
        latency = None if not later else max(0.0, later[0] - t_in)
        entered.append({'region': i, 'entry_time_s': t_in, 'detection_latency_s': latency,
                        'max_depth_m': depth_by_region[i]})
    n = max(1, len(rows))
    last = rows[-1] if rows else {'x_m': math.nan, 'y_m': math.nan, 't_s': 0.0,
                                  'landmarks_mapped': 0.0,
                                  'x_est_m': math.nan, 'y_est_m': math.nan,
                                  'psi_est_rad': math.nan, 'psi_rad': math.nan}
    sim_t = last['t_s']
    first = onsets[0]['t_s'] if onsets else None
    final_true = math.hypot(last['x_m'] - goal[0], last['y_m'] - goal[1])
    false_det = sum(1 for d in onsets if not d['on_rough_ground'])
    late = [e for e in entered
            if e['detection_latency_s'] is None or e['detection_latency_s'] > DETECTION_DEADLINE_S]
    penetration = max(0.0, max_depth)
    checks = {
        'true_goal': final_true <= tolerance_m + SUCCESS_MARGIN_M,
        'no_false_detection': false_det == 0,
        'penetration': penetration <= MAX_PENETRATION_M,
        'entered_regions_detected': not late,
    }
    nees_mean = nees_sum / nees_n if nees_n else None
    lo, hi = nees_band(3, 1)
    true_xy = [(float(a), float(c)) for a, c in (sensor.landmarks if sensor is not None else [])]
    dup = matched = None
    if final_landmarks is not None and sensor is not None:
        dup, matched = landmark_duplicates(list(final_landmarks), true_xy)
    start = rows[0] if rows else None
    straight = math.hypot(goal[0] - start['x_m'], goal[1] - start['y_m']) if start else None
    cruise = statistics.median(open_speeds) if open_speeds else None
    ratio = (goal_t / (straight / cruise) if goal_t is not None and cruise and straight
             else None)
    final_nees = position_nees(last) if 'p_xx' in last else None
    moving = [r for r in rows if goal_t is None or r['t_s'] < goal_t]
    stall = longest_without_progress_s(
        [round(r['t_s'] * 1e9) for r in moving],
        [math.hypot(r['x_est_m'] - goal[0], r['y_est_m'] - goal[1]) for r in moving],
        [int(r.get('goal_status', 0.0)) == GoalStatus.RELOCALISING for r in moving],
        [(r['x_est_m'], r['y_est_m']) for r in moving])
    return {
        'scenario': scenario, 'seed': seed, 'avoidance_mode': mode, 'steps': len(rows),
        'sim_time_s': round(sim_t, 6), 'end_reason': end_reason,
        'longest_without_progress_s': round(stall, 6),
        'success': all(checks.values()), 'success_checks': checks,
        'goal_reached': claim == 'reached', 'goal_reached_time_s': goal_t,
        'goal_claim': claim, 'goal_claim_radius95_m': claim_r95,
        'false_claim': claim == 'reached' and final_true > tolerance_m + SUCCESS_MARGIN_M,
        'relocalisations': reloc_count, 'relocalisation_time_s': round(reloc_steps * dt, 6),
        'goal_tolerance_m': tolerance_m,
        'final_true_distance_to_goal_m': final_true,
        'straight_line_distance_m': straight, 'cruise_speed_mps': cruise,
        'goal_time_over_straight_line_time': ratio,
        'first_detection_time_s': first, 'detections': len(onsets),
        'false_detections_on_normal_ground': false_det,
        'detection_onsets': onsets,
        'entered_regions': entered, 'regions_detected_late': len(late),
        'avoidance_time_s': avoid_t,
        'time_in_rough_s': round(time_in_rough, 6), 'max_depth_in_rough_m': penetration,
        'slam_position_rmse_m': math.sqrt(sq_pos / n),
        'slam_heading_rmse_rad': math.sqrt(sq_yaw / n),
        'slam_final_position_error_m': math.hypot(last['x_est_m'] - last['x_m'],
                                                  last['y_est_m'] - last['y_m']),
        'slam_final_heading_error_rad': abs(math.remainder(last['psi_est_rad'] - last['psi_rad'],
                                                           2.0 * math.pi)),
        'nees_mean': nees_mean, 'nees_band_95': [lo, hi],
        'nees_in_band': None if nees_mean is None else lo <= nees_mean <= hi,
        'final_position_nees': final_nees,
        'final_inside_ellipse_95': None if final_nees is None else final_nees <= CHI2_2_95,
        'final_radius95_m': (radius95_m(last['p_xx'], last['p_xy'], last['p_yy'])
                             if 'p_xx' in last else None),
        'landmarks_mapped': int(last['landmarks_mapped']), 'landmarks_true': landmarks_true,
        'landmarks_seen': len(seen) if sensor is not None else None,
        'landmarks_matched': matched, 'duplicate_landmarks': dup,
        'wall_time_s': wall_s, 'realtime_factor': sim_t / wall_s if wall_s > 0 else None,
    }
