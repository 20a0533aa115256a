"""DAC observer node (eqs. 29-31) and rough-terrain detector.

Subscribes  /rover/odometry        geometry_msgs/TwistStamped  (base_link) measured V, omega
            /control/thrust        geometry_msgs/WrenchStamped (base_link) applied U_c, -M_c
Publishes   /observer/disturbance  geometry_msgs/AccelStamped  (base_link)
                linear.x = z_t1_hat [m/s^2], angular.z = z_r1_hat [rad/s^2]
            /observer/rough_terrain geometry_msgs/Vector3Stamped (base_link)
                x = 1.0 if rough terrain is detected else 0.0, y = |z_t1_hat| [m/s^2],
                z = detection threshold [m/s^2]
Both are stamped with the odometry stamp t_k.

Thin node: ``rover_observer.stepper.ObserverSequencer`` orders the messages by stamp and
calls ``ObserverStepper``; the values cross the wire with ``rover_common.messages.CODECS``.
"""
from __future__ import annotations

from typing import Any, Mapping

from rover_common.messages import CODECS, Odometry, Thrust
from rover_common.ros import RoverNode, run_node
from rover_observer.settings import LIVE_PARAMS
from rover_observer.stepper import ObserverOutput, ObserverSequencer, build_observer_stepper


class ObserverNode(RoverNode):
    """The DAC observers and the detector behind the graph's topics."""

    NODE = 'dac_observer'
    LIVE = LIVE_PARAMS

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.stepper = build_observer_stepper(self.values)
        self.sequencer = ObserverSequencer(self.stepper, self.values['reorder_window_steps'])
        self._encode_z = CODECS['disturbance'].encode
        self._encode_rough = CODECS['rough_terrain'].encode
        self.advertise_outputs()
        self.subscribe('odometry', self.on_odometry)
        self.subscribe('thrust', self.on_thrust)
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        """Build a candidate observer (raises on invalid values)."""
        build_observer_stepper(values)

    def apply_live(self, values: Mapping[str, Any]) -> None:
        """Apply accepted detector changes (thresholds, dwell counts)."""
        self.stepper.reconfigure(values)

    @property
    def late_steps(self) -> int:
        """Steps computed with a held command (the command of step k-1 never came)."""
        return self.sequencer.late_steps

    def on_odometry(self, stamp_ns: int, odometry: Odometry) -> None:
        """Take odometry(t_k); publish every step that became computable."""
        if not self.stopped:
            self._publish(self.sequencer.add_odometry(stamp_ns, odometry))

    def on_thrust(self, stamp_ns: int, thrust: Thrust) -> None:
        """Take the command of step t_k; publish every step that became computable."""
        if not self.stopped:
            self._publish(self.sequencer.add_thrust(stamp_ns, thrust))

    def _publish(self, outputs: list[tuple[int, ObserverOutput]]) -> None:
        for t_ns, o in outputs:
            self.publish('disturbance', self._encode_z(t_ns, o.disturbance))
            self.publish('rough_terrain', self._encode_rough(t_ns, o.rough_terrain))

    def stats(self) -> dict[str, Any]:
        """Counters, the steps computed with a held command, the longest wait for one.

        ``max_wait_steps``: the most odometries beyond step k that were here when step k got
        its own command (at most ``reorder_window_steps``).
        """
        return {**super().stats(), 'late_steps': self.late_steps,
                'max_wait_steps': self.sequencer.max_wait_steps}


def main(args: list[str] | None = None) -> int:
    """Run the observer node (``ros2 run rover_observer dac_observer``)."""
    return run_node(ObserverNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
