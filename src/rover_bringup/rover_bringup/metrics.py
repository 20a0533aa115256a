"""Run metrics from trajectory rows, judged on the true state (pure core: no rclpy).

The headless runner and the launcher's monitor build the same rows
(``headless.make_row``), so both summarise a run with :func:`summarize`. Ground truth
is used here only, never in the estimators. :class:`RunMetrics` computes the same summary
row by row as the rows come (one pass, bounded memory: the headless runner streams), and
:func:`summarize` is that over a sequence.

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

**Predicted success** (issue 17). ``predicted_success_probability`` is the probability, under
the final estimate's Gaussian N(p_hat, P_xy) (its final position and 2x2 position covariance),
that the true position is within ``goal_tolerance_m + SUCCESS_MARGIN_M`` of the goal
(``rover_guidance.goal_claim.probability_within_m``): the chance of the distance check of
success that the rover itself can see. Over a campaign its mean is the success rate a calibrated
filter predicts for those worlds, against the measured rate. In the same way
``predicted_slam_final_error_ok_probability`` is the probability under N(0, P_xy) that the
final position error is at most ``SLAM_FINAL_ERROR_M`` (issue 17's 0.10 m target).
"""
from __future__ import annotations

import math
import statistics
import tempfile
from array import array
from collections import deque
from typing import Any, Final, Iterable, Mapping, Sequence

from rover_common import stats
from rover_common.run_end import ProgressClock
from rover_guidance.goal_claim import CHI2_2_95, GoalStatus, probability_within_m, radius95_m

SUCCESS_MARGIN_M: Final[float] = 0.05      # ours (issue 8): true final distance <= tol + this
MAX_PENETRATION_M: Final[float] = 0.15     # ours (issue 8)
DETECTION_DEADLINE_S: Final[float] = 2.0   # ours (issue 8)
SLAM_FINAL_ERROR_M: Final[float] = 0.10     # issue 17: final SLAM position error target
ENTRY_DEPTH_M: Final[float] = 0.02         # ours: a region counts as entered this deep
EARLY_DETECTION_S: Final[float] = 1.0      # ours: a detection this long before the centre
#                                            crosses the edge (a track touched first) counts
LANDMARK_MATCH_M: Final[float] = 0.5       # ours: a mapped landmark further from every true
#                                            one than this is spurious
OPEN_GROUND_GOAL_M: Final[float] = 2.0     # ours: "open ground" for the cruise speed: this far
OPEN_GROUND_EDGE_M: Final[float] = 1.0     # from the goal and from every region edge
MEDIAN_MEMORY_VALUES: Final[int] = 1 << 16  # ours: open-ground speeds kept in memory (512 KiB)


def nees_band(dof: int, samples: int, confidence: float = 0.95) -> tuple[float, float]:
    """Two-sided ``confidence`` interval of the mean of ``samples`` chi^2(``dof``) draws.

    ``chi2_ppf(alpha / 2, dof * samples) / samples`` to ``chi2_ppf(1 - alpha / 2, ...) /
    samples`` (:func:`rover_common.stats.chi2_ppf`, correctly rounded).
    """
    lo = (1.0 - confidence) / 2.0
    n = dof * samples
    return stats.chi2_ppf(lo, n) / samples, stats.chi2_ppf(1.0 - lo, n) / samples


def calibration_band(runs: int, p: float = 0.95,
                     confidence: float = 0.95) -> tuple[float, float]:
    """Two-sided ``confidence`` interval of the inside-fraction of ``runs`` Bernoulli(p) runs.

    The binomial quantiles (:func:`rover_common.stats.binom_ppf`) over ``runs``.
    """
    lo = (1.0 - confidence) / 2.0
    return stats.binom_ppf(lo, runs, p) / runs, stats.binom_ppf(1.0 - lo, runs, p) / runs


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


def predicted_error_within_probability(row: Mapping[str, float], radius_m: float) -> float | None:
    """P(|true - estimated position| <= ``radius_m``) under the row's N(0, P_xy); None without P.

    For an isotropic P_xy = s^2 I it is ``1 - exp(-R^2 / (2 s^2))``.
    """
    if 'p_xx' not in row:
        return None
    return probability_within_m(0.0, 0.0, row['p_xx'], row['p_xy'], row['p_yy'], radius_m)


def predicted_success_probability(row: Mapping[str, float], goal: tuple[float, float],
                                  radius_m: float) -> float | None:
    """P(true position within ``radius_m`` of ``goal``) under the row's N(p_hat, P_xy).

    None without a covariance in the row. For an isotropic P_xy = s^2 I centred on the goal it
    is ``1 - exp(-R^2 / (2 s^2))``.
    """
    if 'p_xx' not in row:
        return None
    return probability_within_m(row['x_est_m'] - goal[0], row['y_est_m'] - goal[1],
                                row['p_xx'], row['p_xy'], row['p_yy'], radius_m)


def landmark_duplicates(mapped: Sequence[tuple[float, float]],
                        true_xy: Sequence[tuple[float, float]]) -> tuple[int, int]:
    """(duplicates, matched): mapped landmarks left over by a one-to-one match, and the pairs.

    Mapped and true landmarks are paired one to one, each pair within ``LANDMARK_MATCH_M``, as
    many pairs as there can be (a maximum bipartite matching: augmenting paths, the nearest
    candidate tried first). A mapped landmark left without a partner is a duplicate (two mapped
    for one true landmark) or spurious. Two true landmarks closer together than the map's error
    are not scored as a duplicate and a missing landmark, as giving each mapped landmark its
    nearest true one did (issue 17: four of seed 11's 200 ``long`` worlds).
    """
    cell = LANDMARK_MATCH_M
    grid: dict[tuple[int, int], list[int]] = {}
    for j, (x, y) in enumerate(true_xy):
        grid.setdefault((math.floor(x / cell), math.floor(y / cell)), []).append(j)
    candidates: list[list[int]] = []
    for mx, my in mapped:
        if not (math.isfinite(mx) and math.isfinite(my)):  # spurious, whatever the map holds
            candidates.append([])
            continue
        cx, cy = math.floor(mx / cell), math.floor(my / cell)
        near = sorted((math.hypot(mx - true_xy[j][0], my - true_xy[j][1]), j)
                      for gx in (cx - 1, cx, cx + 1) for gy in (cy - 1, cy, cy + 1)
                      for j in grid.get((gx, gy), ()))
        candidates.append([j for d, j in near if d <= LANDMARK_MATCH_M])
    owner: dict[int, int] = {}  # true landmark -> the mapped one paired with it
    for i in range(len(mapped)):
        _augment(i, candidates, owner)
    return len(mapped) - len(owner), len(owner)


def _augment(start: int, candidates: Sequence[Sequence[int]], owner: dict[int, int]) -> bool:
    """Pair mapped landmark ``start`` along an augmenting path (Kuhn), if there is one.

    Depth-first over the candidates, without recursion; on reaching a free true landmark every
    mapped landmark on the path takes the true one it was trying.
    """
    seen: set[int] = set()
    trying: dict[int, int] = {}
    stack = [(start, iter(candidates[start]))]
    while stack:
        i, untried = stack[-1]
        for j in untried:
            if j in seen:
                continue
            seen.add(j)
            trying[i] = j
            if j not in owner:
                for m, _ in stack:
                    owner[trying[m]] = m
                return True
            stack.append((owner[j], iter(candidates[owner[j]])))
            break
        else:
            stack.pop()
    return False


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


class StreamingMedian:
    """Exact ``statistics.median`` of a stream of non-negative floats, in bounded memory.

    Up to ``cap`` values are kept in memory (8 bytes each); beyond that they go to a temporary
    file in blocks of ``cap``, and the median is selected exactly from the file by a radix
    selection on the values' bit patterns (non-negative IEEE 754 doubles order as their
    unsigned 64-bit patterns), 16 bits per pass over the file. The result is the same float
    as ``statistics.median`` of the values.
    """

    def __init__(self, cap: int = MEDIAN_MEMORY_VALUES) -> None:
        self.cap = max(1, int(cap))
        self.n = 0
        self._buf = array('d')
        self._file: Any = None  # the spilled blocks, once there are more than ``cap`` values

    @property
    def spilled(self) -> bool:
        """Whether values went to the temporary file."""
        return self._file is not None

    def add(self, value: float) -> None:
        """Take one value (>= 0)."""
        self._buf.append(value)
        self.n += 1
        if len(self._buf) >= self.cap:
            self._spill()

    def _spill(self) -> None:
        if self._file is None:
            self._file = tempfile.TemporaryFile(prefix='rover_median_')
        self._file.seek(0, 2)
        self._buf.tofile(self._file)
        self._buf = array('d')

    def median(self) -> float | None:
        """Return the median of the values taken (None if there are none)."""
        if self.n == 0:
            return None
        if self._file is None:
            return statistics.median(self._buf)
        self._spill()
        i = self.n // 2
        if self.n % 2:
            return self._kth(i)
        return (self._kth(i - 1) + self._kth(i)) / 2

    def _kth(self, k: int) -> float:
        """Return the k-th smallest value (0-based) of the spilled ones."""
        import numpy as np
        prefix = mask = 0
        for shift in (48, 32, 16, 0):
            counts = np.zeros(1 << 16, dtype=np.int64)
            self._file.seek(0)
            while block := self._file.read(8 * self.cap):
                bits = np.frombuffer(block, dtype=np.float64).view(np.uint64)
                if mask:
                    bits = bits[(bits & np.uint64(mask)) == np.uint64(prefix)]
                counts += np.bincount(((bits >> np.uint64(shift)) & np.uint64(0xFFFF))
                                      .astype(np.intp), minlength=1 << 16)
            cum = np.cumsum(counts)
            digit = int(np.searchsorted(cum, k, side='right'))
            k -= int(cum[digit - 1]) if digit else 0
            prefix |= digit << shift
            mask |= 0xFFFF << shift
        return float(np.array([prefix], dtype=np.uint64).view(np.float64)[0])

    def close(self) -> None:
        """Drop the values (and the temporary file)."""
        if self._file is not None:
            self._file.close()
            self._file = None
        self._buf = array('d')


class RunMetrics:
    """The run summary of :func:`summarize`, computed row by row in one pass (bounded memory).

    ``add(row)`` takes the trajectory rows in stamp order; :meth:`summary` returns what
    ``summarize(rows, ...)`` returns for them, to the last bit. Per run it keeps the first and
    the last row, the detection onsets, the set of landmarks seen, the squares visited (the
    no-progress clock's), the detection times of the last ``EARLY_DETECTION_S`` and the
    open-ground speeds for their median (:class:`StreamingMedian`: in memory up to
    ``median_cap`` values, then in a temporary file), never the rows.
    The arguments are those of :func:`summarize` (:func:`scoring_context`).
    """

    def __init__(self, *, sim: Any, goal: tuple[float, float], tolerance_m: float,
                 scenario: str, seed: int, mode: str, landmarks_true: int, sensor: Any = None,
                 median_cap: int = MEDIAN_MEMORY_VALUES) -> None:
        self.goal, self.tolerance_m = goal, tolerance_m
        self.scenario, self.seed, self.mode = scenario, seed, mode
        self.landmarks_true, self.sensor = landmarks_true, sensor
        self.field = sim.dynamics.field
        self.regions = self.field.regions
        self.b = sim.dynamics.rover.half_gauge_b_m
        self.dt = sim.dt_s
        self.steps = 0
        self.first: Mapping[str, float] | None = None
        self.last: Mapping[str, float] | None = None
        self.onsets: list[dict[str, Any]] = []
        self._was = False
        self.goal_t: float | None = None
        self.claim: str | None = None   # 'reached' (a certain claim) or 'uncertain', at the hold
        self.claim_r95: float | None = None
        self.reloc_steps = self.reloc_count = 0
        self._was_reloc = False
        self.time_in_rough = 0.0
        self.max_depth = 0.0
        self.sq_pos = self.sq_yaw = 0.0
        self.entry_t: list[float | None] = [None] * len(self.regions)
        self.depth_by_region = [0.0] * len(self.regions)
        # detection latency of each entered region: the first detection at or after
        # entry - EARLY_DETECTION_S; regions entered with none yet wait in _pending
        self.latency: list[float | None] = [None] * len(self.regions)
        self._pending: list[int] = []
        self._recent_det: deque[float] = deque()  # detection times of the last EARLY_DETECTION_S
        self.nees_sum, self.nees_n = 0.0, 0
        self.seen: set[int] = set()
        self.open_speeds = StreamingMedian(median_cap)
        # avoidance time (cf. Fig. 6(c)): set up at the first onset
        self._avoid: tuple[float, float, float, float, float, float] | None = None
        self.avoid_t: float | None = None
        # the longest stretch without progress while moving (before the goal hold)
        self._stall_clock = ProgressClock()
        self.stall = 0.0
        self.closer = 0.0   # the longest stretch without a new best distance (ProgressClock)

    def add(self, r: Mapping[str, float]) -> None:
        """Take the next trajectory row."""
        field_, regions, goal = self.field, self.regions, self.goal
        self.steps += 1
        if self.first is None:
            self.first = r
        self.last = r
        t = r['t_s']
        x, y, psi = r['x_m'], r['y_m'], r['psi_rad']
        det = r['detected'] > 0.5
        rough = field_.roughness(x, y)
        if det:
            for i in self._pending:
                self.latency[i] = max(0.0, t - self.entry_t[i])  # type: ignore[operator]
            self._pending.clear()
            self._recent_det.append(t)
        while self._recent_det and self._recent_det[0] < t - EARLY_DETECTION_S:
            self._recent_det.popleft()  # too early for any region entered from now on
        if det and not self._was:
            nx, ny = -math.sin(psi) * self.b, math.cos(psi) * self.b
            touching = max(rough, field_.roughness(x + nx, y + ny),
                           field_.roughness(x - nx, y - ny))
            self.onsets.append({'t_s': t, 'x_m': x, 'y_m': y,
                                'on_rough_ground': bool(touching >= 0.05)})
            if len(self.onsets) == 1 and regions:
                first = self.first
                sx, sy = first['x_m'], first['y_m']
                ux, uy = goal[0] - sx, goal[1] - sy
                norm = math.hypot(ux, uy) or 1.0
                ux, uy = ux / norm, uy / norm
                o = self.onsets[0]
                reg = min(regions, key=lambda g: math.hypot(o['x_m'] - g.x_m, o['y_m'] - g.y_m))
                beyond = (reg.x_m - sx) * ux + (reg.y_m - sy) * uy + reg.radius_m
                self._avoid = (sx, sy, ux, uy, beyond, o['t_s'])
        self._was = det
        if self._avoid is not None and self.avoid_t is None:
            sx, sy, ux, uy, beyond, t_onset = self._avoid
            if t >= t_onset and (x - sx) * ux + (y - sy) * uy > beyond:
                self.avoid_t = t - t_onset
        if rough >= 0.5:
            self.time_in_rough += self.dt
        edge = math.inf
        for i, reg in enumerate(regions):
            depth = reg.radius_m - math.hypot(x - reg.x_m, y - reg.y_m)
            edge = min(edge, -depth)
            self.max_depth = max(self.max_depth, depth)
            self.depth_by_region[i] = max(self.depth_by_region[i], depth)
            if self.entry_t[i] is None and depth > ENTRY_DEPTH_M:
                self.entry_t[i] = t
                if self._recent_det:
                    self.latency[i] = max(0.0, self._recent_det[0] - t)
                else:
                    self._pending.append(i)
        ex, ey = r['x_est_m'] - x, r['y_est_m'] - y
        eyaw = math.atan2(math.sin(r['psi_est_rad'] - psi), math.cos(r['psi_est_rad'] - psi))
        self.sq_pos += ex * ex + ey * ey
        self.sq_yaw += eyaw * eyaw
        if 'p_xx' in r:
            q = pose_nees(r)
            if q is not None:
                self.nees_sum += q
                self.nees_n += 1
        if self.sensor is not None:
            self.seen.update(self.sensor.visible(x, y, psi))
        if (not det and edge > OPEN_GROUND_EDGE_M and t > 10.0
                and math.hypot(x - goal[0], y - goal[1]) > OPEN_GROUND_GOAL_M):
            self.open_speeds.add(abs(r['v_mps']))
        status = int(r.get('goal_status', 0.0))
        relocalising = status == GoalStatus.RELOCALISING
        if relocalising:
            self.reloc_steps += 1
            self.reloc_count += not self._was_reloc
        self._was_reloc = relocalising
        holds = r['v_x_mps'] == 0.0 and r['v_y_mps'] == 0.0
        if self.goal_t is None and not holds:  # moving: the steps before the goal hold
            if relocalising:
                self._stall_clock = self._stall_clock.fresh()
            else:
                t_ns = round(t * 1e9)
                self.stall = max(self.stall, self._stall_clock.update(
                    t_ns, math.hypot(r['x_est_m'] - goal[0], r['y_est_m'] - goal[1]),
                    (r['x_est_m'], r['y_est_m'])))
                self.closer = max(self.closer, self._stall_clock.since_best_s(t_ns))
        if self.goal_t is None and holds:
            self.goal_t = t
            self.claim = 'uncertain' if status == GoalStatus.UNCERTAIN else 'reached'
            self.claim_r95 = radius95_m(r['p_xx'], r['p_xy'], r['p_yy']) if 'p_xx' in r else None

    def summary(self, *, wall_s: float,
                final_landmarks: Sequence[tuple[float, float]] | None = None,
                end_reason: str | None = None) -> dict[str, Any]:
        """Return the run summary of the rows taken (:func:`summarize`)."""
        goal, tolerance_m, sensor = self.goal, self.tolerance_m, self.sensor
        onsets, goal_t = self.onsets, self.goal_t
        entered = []
        for i, t_in in enumerate(self.entry_t):
            if t_in is None:
                continue
            entered.append({'region': i, 'entry_time_s': t_in,
                            'detection_latency_s': self.latency[i],
                            'max_depth_m': self.depth_by_region[i]})
        n = max(1, self.steps)
        last = self.last if self.last is not None else {
            'x_m': math.nan, 'y_m': math.nan, 't_s': 0.0, 'landmarks_mapped': 0.0,
            'x_est_m': math.nan, 'y_est_m': math.nan, 'psi_est_rad': math.nan,
            'psi_rad': math.nan}
        sim_t = last['t_s']
        first = onsets[0]['t_s'] if onsets else None
        final_true = math.hypot(last['x_m'] - goal[0], last['y_m'] - goal[1])
        false_det = sum(1 for d in onsets if not d['on_rough_ground'])
        late = [e for e in entered if e['detection_latency_s'] is None
                or e['detection_latency_s'] > DETECTION_DEADLINE_S]
        penetration = max(0.0, self.max_depth)
        checks = {
            'true_goal': final_true <= tolerance_m + SUCCESS_MARGIN_M,
            'no_false_detection': false_det == 0,
            'penetration': penetration <= MAX_PENETRATION_M,
            'entered_regions_detected': not late,
        }
        nees_mean = self.nees_sum / self.nees_n if self.nees_n else None
        lo, hi = nees_band(3, 1)
        true_xy = [(float(a), float(c))
                   for a, c in (sensor.landmarks if sensor is not None else [])]
        dup = matched = None
        if final_landmarks is not None and sensor is not None:
            dup, matched = landmark_duplicates(list(final_landmarks), true_xy)
        start = self.first
        straight = math.hypot(goal[0] - start['x_m'], goal[1] - start['y_m']) if start else None
        cruise = self.open_speeds.median()
        ratio = (goal_t / (straight / cruise) if goal_t is not None and cruise and straight
                 else None)
        final_nees = position_nees(last) if 'p_xx' in last else None
        claim = self.claim
        return {
            'scenario': self.scenario, 'seed': self.seed, 'avoidance_mode': self.mode,
            'steps': self.steps,
            'sim_time_s': round(sim_t, 6), 'end_reason': end_reason,
            'longest_without_progress_s': round(self.stall, 6),
            'longest_without_closer_s': round(self.closer, 6),
            'success': all(checks.values()), 'success_checks': checks,
            'goal_reached': claim == 'reached', 'goal_reached_time_s': goal_t,
            'goal_claim': claim, 'goal_claim_radius95_m': self.claim_r95,
            'false_claim': claim == 'reached' and final_true > tolerance_m + SUCCESS_MARGIN_M,
            'relocalisations': self.reloc_count,
            'relocalisation_time_s': round(self.reloc_steps * self.dt, 6),
            'goal_tolerance_m': tolerance_m,
            'final_true_distance_to_goal_m': final_true,
            'straight_line_distance_m': straight, 'cruise_speed_mps': cruise,
            'goal_time_over_straight_line_time': ratio,
            'first_detection_time_s': first, 'detections': len(onsets),
            'false_detections_on_normal_ground': false_det,
            'detection_onsets': onsets,
            'entered_regions': entered, 'regions_detected_late': len(late),
            'avoidance_time_s': self.avoid_t,
            'time_in_rough_s': round(self.time_in_rough, 6), 'max_depth_in_rough_m': penetration,
            'slam_position_rmse_m': math.sqrt(self.sq_pos / n),
            'slam_heading_rmse_rad': math.sqrt(self.sq_yaw / n),
            'slam_final_position_error_m': math.hypot(last['x_est_m'] - last['x_m'],
                                                      last['y_est_m'] - last['y_m']),
            'slam_final_heading_error_rad': abs(math.remainder(
                last['psi_est_rad'] - last['psi_rad'], 2.0 * math.pi)),
            'nees_mean': nees_mean, 'nees_band_95': [lo, hi],
            'nees_in_band': None if nees_mean is None else lo <= nees_mean <= hi,
            'final_position_nees': final_nees,
            'final_inside_ellipse_95': None if final_nees is None else final_nees <= CHI2_2_95,
            'final_radius95_m': (radius95_m(last['p_xx'], last['p_xy'], last['p_yy'])
                                 if 'p_xx' in last else None),
            'predicted_success_probability': predicted_success_probability(
                last, goal, tolerance_m + SUCCESS_MARGIN_M),
            'predicted_slam_final_error_ok_probability': predicted_error_within_probability(
                last, SLAM_FINAL_ERROR_M),
            'landmarks_mapped': int(last['landmarks_mapped']),
            'landmarks_true': self.landmarks_true,
            'landmarks_seen': len(self.seen) if sensor is not None else None,
            'landmarks_matched': matched, 'duplicate_landmarks': dup,
            'wall_time_s': wall_s, 'realtime_factor': sim_t / wall_s if wall_s > 0 else None,
        }


def summarize(rows: Iterable[Mapping[str, float]], *, sim: Any, goal: tuple[float, float],
              tolerance_m: float, scenario: str, seed: int, mode: str, landmarks_true: int,
              wall_s: float, sensor: Any = None,
              final_landmarks: Sequence[tuple[float, float]] | None = None,
              end_reason: str | None = None) -> dict[str, Any]:
    """Run summary from trajectory rows: any iterable in stamp order, one pass (RunMetrics).

    ``sim`` is the simulator core (terrain and geometry), ``sensor`` the range/bearing core
    (which landmarks the rover saw), ``final_landmarks`` the last published map,
    ``end_reason`` how the run ended (``rover_common.run_end.RunEnd.reason``; None: not told).
    """
    m = RunMetrics(sim=sim, goal=goal, tolerance_m=tolerance_m, scenario=scenario, seed=seed,
                   mode=mode, landmarks_true=landmarks_true, sensor=sensor)
    try:
        for r in rows:
            m.add(r)
        return m.summary(wall_s=wall_s, final_landmarks=final_landmarks, end_reason=end_reason)
    finally:
        m.open_speeds.close()
