"""Potential-field guidance node (eqs. 21-28) with the moving repulsive potential (32-36).

Graph node ``potential_guidance``:

Subscribes  /slam/pose              PoseWithCovarianceStamped (map)
            /slam/landmarks         PoseArray (map): obstacles of eq. (22)
            /observer/disturbance   AccelStamped (base_link): linear.x = z_t1_hat
            /observer/rough_terrain Vector3Stamped (base_link): x = detected
Publishes   /guidance/setpoint      PoseStamped (map): x_c, y_c (27-28), yaw psi_c (26)
            /guidance/velocity      TwistStamped (map): linear = (v_x, v_y) of (23)-(24);
                                    exactly zero once the goal is reached (the controller
                                    then holds)
            /guidance/hazards       PoseArray (map): every remembered hazard point [m]
                                    (position x, y; z = 0; identity orientation), one message
                                    per step, empty before the first detection.
                                    avoidance_mode 'region': the region points, each the
                                    centre of a disc of radius hazard_inflation_m;
                                    'origin_free': one centre per hazard; 'paper': the moving
                                    centre (32)-(33).

All four inputs are matched by exact stamp t_k; :class:`rover_guidance.stepper.GuidanceStepper`
steps; the outputs carry t_k. Values are decoded and encoded with
``rover_common.messages.CODECS``.
"""
from __future__ import annotations

import dataclasses
from typing import Any, Mapping

from rover_common.messages import CODECS
from rover_common.ros import RoverNode, run_node
from rover_guidance.settings import GUIDANCE_SPECS, apply_scenario
from rover_guidance.stepper import build_guidance_stepper

# not live: the core reads these once at start (the episode gap, the paper centre), or they
# bound an input the launcher's monitor checks with the start value (the array limit)
FROZEN = frozenset({'scenario_file', 'goal', 'avoidance_mode', 'dt_s', 'hazard_episode_gap_s',
                    'hazard_initial', 'max_map_landmarks'})


class GuidanceNode(RoverNode):
    """Decode, sync by stamp, step the guidance, encode."""

    NODE = 'potential_guidance'
    LIVE = frozenset(s.name for s in GUIDANCE_SPECS) - FROZEN

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.stepper = build_guidance_stepper(self.values)
        self.advertise_outputs()
        self.match_inputs()
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        """Build a candidate stepper (raises on invalid values)."""
        build_guidance_stepper(values)

    def apply_live(self, values: Mapping[str, Any]) -> None:
        """Swap the configuration; the hazards already in the map are kept."""
        self.stepper.reconfigure(apply_scenario(values))

    def step(self, t_ns: int, group: Mapping[str, Any]) -> None:
        """Step k with its matched inputs; publish its outputs."""
        if self.stopped:
            return
        out = self.stepper.step(t_ns, group['slam_pose'], group['slam_landmarks'],
                                group['disturbance'], group['rough_terrain'])
        self.publish('setpoint', CODECS['setpoint'].encode(t_ns, out.setpoint))
        self.publish('velocity', CODECS['velocity'].encode(t_ns, out.velocity))
        self.publish('hazards', CODECS['hazards'].encode(t_ns, out.hazards))

    def stats(self) -> dict[str, Any]:
        """Counters, with the synchroniser's."""
        return {**super().stats(), 'sync': dataclasses.asdict(self.sync.stats)}


def main(args: list[str] | None = None) -> int:
    """Run the node (``ros2 run rover_guidance potential_guidance``)."""
    return run_node(GuidanceNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
