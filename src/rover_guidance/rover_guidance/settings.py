"""Parameters of the guidance node and the core they build (no rclpy).

Each default is defined once, in :data:`GUIDANCE_SPECS`; the core's :class:`GuidanceConfig`
has none and is built from resolved values (:func:`guidance_config`, :func:`default_config`).
The stepper is built in ``rover_guidance.stepper`` (``build_guidance_stepper``).
"""
from __future__ import annotations

import dataclasses
import enum
from typing import Any, Mapping

from rover_common import paper
from rover_common.params import ParamSpec, check_values, resolve
from rover_common.scenario import load_scenario
from rover_guidance.config import (AvoidanceMode, Circulation, GuidanceConfig, GuidanceError,
                                   LookaheadNorm)
from rover_guidance.goal_claim import CLAIM_RULES, ClaimConfig
from rover_guidance.guidance import PotentialGuidance

GUIDANCE_SPECS = (
    ParamSpec(name='dt_s', default=paper.DT_S, source='paper',
              description='guidance period [s] (Table II)'),
    ParamSpec(name='scenario_file', default='',
              description='scenario YAML; its goal overrides the goal parameter'),
    ParamSpec(name='goal', default=[7.0, 4.0], source='paper',
              description='destination x_d [m] (Table II)'),
    ParamSpec(name='c_s', default=0.06, source='paper',
              description='steering potential C_s (Table II)'),
    ParamSpec(name='l_s', default=0.3, source='paper',
              description='steering potential L_s (Table II)'),
    ParamSpec(name='obstacle_c_r', default=0.0001, source='paper',
              description='obstacle potential C_r (Table II)'),
    ParamSpec(name='obstacle_l_r', default=0.5, source='paper',
              description='obstacle potential L_r [m] (Table II)'),
    ParamSpec(name='hazard_c_r', default=0.3, source='paper',
              description='sigmoid potential C_r (Table V)'),
    ParamSpec(name='hazard_l_r', default=0.6, source='paper',
              description='sigmoid potential L_r [m] (Table V)'),
    ParamSpec(name='sigmoid_gamma', default=2.5, source='paper',
              description='sigmoid gradient gamma (Table V, printed alpha)'),
    ParamSpec(name='sigmoid_z_bar', default=0.4, source='paper',
              description='sigmoid threshold z_bar_t1 [m/s^2] (Table V)'),
    ParamSpec(name='hazard_initial', default=[100.0, 100.0], source='paper',
              description='initial position of the moving potential [m] (Table V)'),
    ParamSpec(name='hazard_distance_r_m', default=0.3, description='R of eqs. (32)-(33) [m]'),
    ParamSpec(name='avoidance_mode', default='region',
              description="'region' (ours, default: points remembered along the detected "
                          "track), 'origin_free' (ours: one point per detection) or 'paper' "
                          '(eqs. 32-33 as printed)'),
    ParamSpec(name='circulation_gain', default=1.0,
              description='tangential/radial ratio of the hazard field (ours; 0 = pure gradient)'),
    ParamSpec(name='circulation', default='goal_directed',
              description="side of the circulation: 'goal_directed' (ours: toward the goal's "
                          "side, fading behind the hazard) or 'fixed' (side chosen at the "
                          'detection onset)'),
    ParamSpec(name='circulation_cluster_gap_m', default=1.45,
              description="circulation 'goal_directed': hazards whose remembered points come "
                          'this close are one obstacle, around which the side of the '
                          'circulation flips at most circulation_cluster_flips times (ours, '
                          'issue 17: the field of eq. (35) at f = 0.5 blocks any gap between two '
                          'points closer than 1.46 m; flipping at each of two such hazards in '
                          'turn swept the rover to and fro in front of the gap) [m]; 0 = every '
                          'hazard alone (the earlier rule)'),
    ParamSpec(name='circulation_cluster_flips', default=1,
              description='side flips of the goal-directed circulation around one obstacle of '
                          'several hazards (circulation_cluster_gap_m), counted over its hazards '
                          'since each was met (ours, issue 17); 0 = the side never flips there'),
    ParamSpec(name='backout_circulation_gain', default=2.0,
              description='while the detection holds and the side of the circulation is held by '
                          'the cluster rule (circulation_cluster_flips spent), the back-out '
                          'gets the tangent of that side, this ratio times (1 + cos phi) / 2 '
                          '(ours, issue 17: reversing onto its own track made following a '
                          "disc's edge stutter, a few cm at a time); 0 = the earlier back-out"),
    ParamSpec(name='default_side', default=1,
              description='+1: deviate right of a hazard dead ahead, -1: left'),
    ParamSpec(name='lookahead_norm', default='euclidean',
              description="distance in eqs. (27)-(28): 'euclidean' (ours) or 'per_axis' "
                          '(printed)'),
    ParamSpec(name='goal_tolerance_m', default=0.3,
              description='success radius around the goal [m] (judged on the true pose)'),
    ParamSpec(name='goal_stop_radius_m', default=0.15,
              description="'goal reached': the rover holds once the SLAM estimate is this "
                          'close to the goal [m]; <= goal_tolerance_m (= it: the earlier '
                          'behaviour)'),
    ParamSpec(name='claim_radius_m', default=0.35,
              description="'goal reached' needs the estimate within goal_stop_radius_m and the "
                          'true position within this of the goal at 95 % by claim_rule [m] (ours, '
                          'issue 17: = goal_tolerance_m + 0.05); 0 = the paper\'s claim by the '
                          'estimate alone'),
    ParamSpec(name='claim_rule', default='probability',
              description="how the 95 % is judged: 'probability' (ours: the Gaussian mass of "
                          'the claim disc, exact) or \'radius\' (ours, stricter: distance + 95 % '
                          'position radius <= claim_radius_m)'),
    ParamSpec(name='claim_confidence', default=0.99,
              description="claim_rule 'probability': 'goal reached' needs P(true position within "
                          'claim_radius_m) >= this (ours: the issue asks 0.95, which made 4 false '
                          'claims in 133 on 200 long worlds; in [0.5, 1))'),
    ParamSpec(name='claim_min_stop_radius_m', default=0.05,
              description='when the claim (or its margin, claim_stop_sigma_scale) fails at '
                          'goal_stop_radius_m but holds nearer, the rover drives closer, down to '
                          'this distance, to make a certain claim [m] (ours)'),
    ParamSpec(name='claim_stop_sigma_scale', default=2.0,
              description='the rover holds at goal_stop_radius_m only where the claim would hold '
                          'with the position sigmas this many times larger, else it drives closer '
                          '(down to claim_min_stop_radius_m): a margin against a filter more '
                          'confident than it should be (ours, issue 17; 1 = earlier; in [1, 10]; '
                          'with approach_speed_floor_mps 0 the approach to it is unbounded)'),
    ParamSpec(name='relocalise_attempts', default=1,
              description='re-localisation detours (drive to within relocalise_range_m of the '
                          'nearest mapped landmark, then back) before the claim is '
                          "'uncertain' (ours); 0 = none"),
    ParamSpec(name='relocalise_range_m', default=1.5,
              description='a re-localisation detour turns back this close to its landmark (by '
                          'the estimate) [m] (ours; the sensor range is 3 m)'),
    ParamSpec(name='relocalise_timeout_s', default=400.0,
              description='a re-localisation detour turns back after this long [s] (ours)'),
    ParamSpec(name='goal_capture_radius_m', default=1.0,
              description='within this distance of the goal, where the straight path to the '
                          'goal is clear of hazard points, the hazard field is limited to 2 '
                          '(d / radius) times the steering field and may oppose the goal '
                          'direction by at most half of it (relaxed smoothly up to twice the '
                          'distance) [m]; 0 = off'),
    ParamSpec(name='capture_goal_scale_m', default=1.0,
              description='a hazard point nearer the goal than this blocks the goal capture '
                          "only for approaches within a cone toward it: its line-of-sight "
                          'clearances (0.45, 0.7) m scale with its distance from the goal / '
                          'this [m] (ours, issue 17: without it a point just before the goal '
                          'blocked every approach and the rover orbited); 0 = unscaled'),
    ParamSpec(name='approach_speed_floor_mps', default=0.04,
              description='floor on the look-ahead length (size of v) exp(-1/d) of eqs. '
                          '(27)-(28) [m/s, with the implicit 1 s of (27)]; 0 = as printed (ours; '
                          'issue 17: 0.04, was 0.03: goal time / ideal on standard worlds '
                          '1.20-1.21 instead of 1.297-1.306)'),
    ParamSpec(name='hazard_merge_radius_m', default=0.8,
              description='a detection onset this close to a known hazard (centre, or any '
                          'region point) re-arms it instead of adding one [m]'),
    ParamSpec(name='hazard_point_spacing_m', default=0.05,
              description="avoidance_mode 'region': a detected step adds its centre (32)-(33)"
                          ' if no point of the region is this close [m]'),
    ParamSpec(name='hazard_inflation_m', default=0.0,
              description="avoidance_mode 'region': radius of the disc around each hazard "
                          'point; eq. (35) is measured from the disc [m]'),
    ParamSpec(name='hazard_episode_gap_s', default=1.0,
              description="avoidance_mode 'region': a detection that drops for less than this"
                          ' and comes back continues its episode (same direction) [s]'),
    ParamSpec(name='hazard_max_points', default=500,
              description="avoidance_mode 'region': bound on the remembered hazard points "
                          '(later ones are dropped)'),
    ParamSpec(name='reverse_while_detected', default=True,
              description='while rough terrain is detected, back out (psi_c = field direction + '
                          'pi) instead of turning in place'),
    ParamSpec(name='max_speed_mps', default=0.0,
              description='cap on the magnitude of the velocity field (eqs. 23-24) [m/s]; 0 = no '
                          'cap'),
    ParamSpec(name='max_map_landmarks', default=1000,
              description='a slam_landmarks message with more landmarks than this is dropped '
                          'as bad input (the node; not used by the core)'),
)


def _choice(kind: type[enum.Enum], name: str, value: Any) -> Any:
    """Return the ``kind`` member of ``value``; GuidanceError names parameter and choices."""
    try:
        return kind(value)
    except ValueError:
        known = ', '.join(repr(m.value) for m in kind)
        raise GuidanceError(f'{name} must be one of {known}, got {value!r}') from None


def apply_scenario(values: Mapping[str, Any]) -> dict[str, Any]:
    """``values`` with the scenario file's goal as ``goal`` (when one is given)."""
    out = dict(values)
    if out.get('scenario_file'):
        out['goal'] = list(load_scenario(out['scenario_file']).goal)
    return out


def default_values() -> dict[str, Any]:
    """Return the resolved defaults of :data:`GUIDANCE_SPECS` (no scenario)."""
    return resolve(GUIDANCE_SPECS, {})


# Core field -> parameter, where the spec's value goes into the config as it is.
_SAME = ('c_s', 'l_s', 'obstacle_c_r', 'obstacle_l_r', 'hazard_c_r', 'hazard_l_r',
         'sigmoid_gamma', 'sigmoid_z_bar', 'hazard_distance_r_m', 'circulation_gain',
         'circulation_cluster_gap_m', 'circulation_cluster_flips', 'backout_circulation_gain',
         'default_side',
         'goal_tolerance_m', 'goal_stop_radius_m', 'goal_capture_radius_m', 'capture_goal_scale_m',
         'approach_speed_floor_mps', 'hazard_merge_radius_m', 'hazard_point_spacing_m',
         'hazard_inflation_m', 'hazard_max_points', 'hazard_episode_gap_s', 'dt_s',
         'max_speed_mps', 'reverse_while_detected')


def guidance_config(v: Mapping[str, Any]) -> GuidanceConfig:
    """Build the core configuration from resolved values (scenario applied).

    Raises GuidanceError naming the bad parameter.
    """
    check_values(GUIDANCE_SPECS, v, GuidanceError, nonnegative_ints=('max_map_landmarks',))
    return GuidanceConfig(
        goal_x_m=v['goal'][0], goal_y_m=v['goal'][1],
        hazard_initial_x_m=v['hazard_initial'][0], hazard_initial_y_m=v['hazard_initial'][1],
        mode=_choice(AvoidanceMode, 'avoidance_mode', v['avoidance_mode']),
        circulation=_choice(Circulation, 'circulation', v['circulation']),
        lookahead_norm=_choice(LookaheadNorm, 'lookahead_norm', v['lookahead_norm']),
        **{name: v[name] for name in _SAME})


def default_config(**changes: Any) -> GuidanceConfig:
    """Return the default configuration (:func:`default_values`) with ``changes``."""
    return dataclasses.replace(guidance_config(default_values()), **changes)


def claim_config(v: Mapping[str, Any]) -> ClaimConfig:
    """Build the goal claim's configuration from resolved values (scenario applied)."""
    for name in ('claim_radius_m', 'relocalise_range_m', 'relocalise_timeout_s'):
        if not v[name] >= 0.0:
            raise GuidanceError(f'{name} must be >= 0, got {v[name]!r}')
    if not 0.0 < v['claim_min_stop_radius_m'] <= v['goal_stop_radius_m']:
        raise GuidanceError('claim_min_stop_radius_m must be in (0, goal_stop_radius_m], got '
                            f"{v['claim_min_stop_radius_m']!r}")
    if not 0.5 <= v['claim_confidence'] < 1.0:
        raise GuidanceError(f"claim_confidence must be in [0.5, 1), got {v['claim_confidence']!r}")
    if not 1.0 <= v['claim_stop_sigma_scale'] <= 10.0:
        raise GuidanceError('claim_stop_sigma_scale must be in [1, 10], got '
                            f"{v['claim_stop_sigma_scale']!r}")
    if v['claim_rule'] not in CLAIM_RULES:
        raise GuidanceError(f"claim_rule must be one of {', '.join(CLAIM_RULES)}, got "
                            f"{v['claim_rule']!r}")
    attempts = v['relocalise_attempts']
    if isinstance(attempts, bool) or not isinstance(attempts, int) or attempts < 0:
        raise GuidanceError(f'relocalise_attempts must be an integer >= 0, got {attempts!r}')
    return ClaimConfig(goal_x_m=v['goal'][0], goal_y_m=v['goal'][1],
                       goal_stop_radius_m=v['goal_stop_radius_m'],
                       min_stop_radius_m=v['claim_min_stop_radius_m'],
                       claim_radius_m=v['claim_radius_m'], relocalise_attempts=attempts,
                       relocalise_range_m=v['relocalise_range_m'],
                       relocalise_timeout_s=v['relocalise_timeout_s'], dt_s=v['dt_s'],
                       claim_rule=v['claim_rule'], confidence=v['claim_confidence'],
                       stop_sigma_scale=v['claim_stop_sigma_scale'])


def build_guidance(v: Mapping[str, Any]) -> PotentialGuidance:
    """Build the guidance core from resolved values (scenario applied)."""
    return PotentialGuidance(config=guidance_config(v))
