"""Issue 9, dropouts: the SLAM coasts through a landmark dropout, the observer through a gap.

Landmarks invisible for a scenario window -> the SLAM coasts on odometry with a growing
covariance and the run goes on; an odometry gap makes the observer skip, not diverge.
"""
from __future__ import annotations

import math
from pathlib import Path

from rclpy.serialization import deserialize_message
from geometry_msgs.msg import PoseArray, PoseWithCovarianceStamped

from rover_bag import open_bag
from rover_bringup.config import default_config_path
from rover_bringup.launcher import LaunchConfig, launch
from rover_common.messages import CODECS, Odometry, SlamPose, Thrust
from rover_observer.stepper import ObserverSequencer, ObserverStepper
from rover_sim.sensor import in_dropout
from support.processes import scenario_file


def test_in_dropout_is_half_open() -> None:
    assert in_dropout(5.0, [(5.0, 9.0)]) and not in_dropout(9.0, [(5.0, 9.0)])
    assert not in_dropout(1.0, [])


def test_landmark_dropout_slam_coasts_and_the_run_goes_on(tmp_path: Path) -> None:
    scen = scenario_file(tmp_path / 'd.yaml', 14.4, landmark_dropouts=[[4.5, 12.6]])
    bag = tmp_path / 'd.mcap'
    summary, rows = launch(LaunchConfig(params=str(default_config_path('params.yaml')),
                                        scenario=str(scen),
                                        record=str(bag), quiet=True, wall_timeout_s=120.0))
    assert summary['graph']['end_reason'] == 'duration' and len(rows) == 161
    with open_bag(bag) as b:
        dets = {m.log_time_ns: len(deserialize_message(m.data, PoseArray).poses)
                for m in b.messages(['/rover/landmark_detections'])}
        var = []
        for m in b.messages(['/slam/pose']):
            p = deserialize_message(m.data, PoseWithCovarianceStamped)
            t = p.header.stamp.sec + p.header.stamp.nanosec * 1e-9
            var.append((t, p.pose.covariance[0] + p.pose.covariance[7]))
    assert sum(dets.values()) > 0
    inside = [v for t, v in var if 4.5 <= t < 12.6]
    assert all(b > a for a, b in zip(inside, inside[1:])), 'covariance must grow while coasting'
    after = [v for t, v in var if t >= 13.5]
    assert after and after[-1] < inside[-1], 'landmarks seen again shrink the covariance'
    err = max(math.hypot(r['x_m'] - r['x_est_m'], r['y_m'] - r['y_est_m']) for r in rows)
    assert err < 0.1, err


def test_an_odometry_gap_does_not_make_the_observer_diverge() -> None:
    from rover_bringup.config import resolve_all
    values = resolve_all(default_config_path('params.yaml'), None)['dac_observer']
    seq = ObserverSequencer(ObserverStepper(values))
    dt = 90_000_000
    out = []
    for k in range(200):
        if 50 <= k < 80:  # 30 steps (2.7 s) of odometry lost; thrust keeps coming
            seq.add_thrust(k * dt, Thrust(0.1, 0.0))
            continue
        out += seq.add_thrust(k * dt, Thrust(0.1, 0.0))
        out += seq.add_odometry(k * dt, Odometry(0.05, 0.0))
    stamps = [t for t, _ in out]
    assert stamps == sorted(stamps) and len(stamps) == 170
    z = [abs(o.z_t1_hat) for _, o in out]
    assert all(math.isfinite(v) for v in z) and max(z[-50:]) < 1.0, max(z[-50:])


def test_an_odometry_gap_does_not_make_the_slam_diverge() -> None:
    """Lose odometry for steps 50-79 of a straight drive; the SLAM lands on dead reckoning.

    Straight drive at 0.05 m/s, no landmarks in view, odometry lost for steps 50-79: the
    SLAM node skips the incomplete steps, predicts across the gap with the last odometry, and
    lands where dead reckoning without a gap does (eq. 38 is exact for omega = 0).
    """
    import rclpy
    from rclpy.context import Context
    from rover_slam.slam_node import SlamNode
    ctx = Context()
    rclpy.init(context=ctx)
    node = SlamNode(context=ctx)
    poses: list[SlamPose] = []

    def publish(key: str, data: bytes) -> None:
        if key == 'slam_pose':
            poses.append(CODECS[key].decode(data)[1])
    node.publish = publish  # type: ignore[method-assign]
    dt = 90_000_000
    try:
        for k in range(120):
            if not 50 <= k < 80:
                node.offer('odometry', k * dt, Odometry(0.05, 0.0))
            node.offer('landmark_detections', k * dt, ())
        x0 = node.values['initial_pose'][0]
        assert len(poses) == 90 and node.stats()['sync']['dropped_incomplete'] == 30
        assert math.isclose(poses[-1].pose.x_m, x0 + 0.05 * 119 * 0.09, abs_tol=1e-9)
        var = [p.cov[0] for p in poses]
        assert all(math.isfinite(v) for v in var) and var[-1] > var[48]
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
