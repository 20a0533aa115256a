"""Marker scenes for the live view and the bag: closed-form ellipses, cadence, path, hazards."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rover_bringup.markers import (
    ADD,
    CYLINDER,
    DELETEALL,
    LINE_STRIP,
    SPHERE,
    MarkerConfig,
    MarkerScene,
    covariance_ellipse,
    ellipse_scale,
)


def test_ellipse_scale_is_the_chi_square_quantile() -> None:
    # k^2 = -2 ln(1 - p): p = 0.95 -> 5.991464547..., the 2-dof chi-square 95 % quantile
    assert ellipse_scale(0.95) ** 2 == pytest.approx(5.991464547107979, rel=1e-12)
    assert ellipse_scale(1.0 - math.exp(-0.5)) == pytest.approx(1.0, rel=1e-12)


def test_axis_aligned_ellipse_has_the_hand_derived_semi_axes() -> None:
    k = ellipse_scale(0.95)
    pts = covariance_ellipse((1.0, 2.0), ((4.0, 0.0), (0.0, 1.0)), probability=0.95, n=8)
    assert len(pts) == 9 and pts[0] == pts[-1]
    # phi = 0: along the major axis (x, sigma 2); phi = 90 deg: minor axis (y, sigma 1)
    assert pts[0] == pytest.approx((1.0 + 2.0 * k, 2.0))
    assert pts[2] == pytest.approx((1.0, 2.0 + k))
    assert pts[4] == pytest.approx((1.0 - 2.0 * k, 2.0))
    # larger variance along y: the major axis turns to y
    pts = covariance_ellipse((0.0, 0.0), ((1.0, 0.0), (0.0, 9.0)), probability=0.95, n=4)
    assert pts[0] == pytest.approx((0.0, 3.0 * k), abs=1e-12)


def test_rotated_ellipse_points_lie_on_the_mahalanobis_contour() -> None:
    cov = np.array([[0.03, 0.012], [0.012, 0.01]])
    k = ellipse_scale(0.9)
    inv = np.linalg.inv(cov)
    pts = covariance_ellipse((-1.0, 0.5), cov.tolist(), probability=0.9, n=36)
    for x, y in pts:
        d = np.array([x + 1.0, y - 0.5])
        assert d @ inv @ d == pytest.approx(k * k, rel=1e-10)
    # the area enclosed (shoelace) tends to pi k^2 sqrt(det C) as n grows
    big = np.array(covariance_ellipse((0.0, 0.0), cov.tolist(), probability=0.9, n=2000))
    area = 0.5 * abs(np.dot(big[:-1, 0], big[1:, 1]) - np.dot(big[1:, 0], big[:-1, 1]))
    assert area == pytest.approx(math.pi * k * k * math.sqrt(np.linalg.det(cov)), rel=1e-5)


def test_bad_covariances_are_refused() -> None:
    with pytest.raises(ValueError, match='positive semi-definite'):
        covariance_ellipse((0.0, 0.0), ((1.0, 2.0), (2.0, 1.0)))
    with pytest.raises(ValueError, match='not finite'):
        covariance_ellipse((0.0, 0.0), ((float('nan'), 0.0), (0.0, 1.0)))
    with pytest.raises(ValueError, match='ellipse_probability'):
        MarkerConfig(ellipse_probability=1.0)
    with pytest.raises(ValueError, match='publish_period_s'):
        MarkerConfig(publish_period_s=0.0)


def _run(scene: MarkerScene, n: int, dt_ns: int = 90_000_000, detected: set[int] = frozenset(),
         covs: bool = True) -> list[int]:
    published = []
    for k in range(n):
        out = scene.step(
            k * dt_ns,
            slam_pose=(k / 64, 0.0, 0.0),
            detected=k in detected,
            landmarks=[(1.0, 1.0)],
            landmark_covs=[[[0.01, 0.0], [0.0, 0.04]]] if covs else None,
            true_pose=(k / 64, 0.001),
        )
        if out is not None:
            published.append(k)
    return published


def test_scenes_come_every_period_of_stamps() -> None:
    scene = MarkerScene(MarkerConfig(publish_period_s=1.0))
    # dt = 0.09 s: the first step at or after 0, 1, 2, ... s  ->  k = 0, 12, 23, 34, 45
    assert _run(scene, 50) == [0, 12, 23, 34, 45]
    # the same stamps give the same cadence (deterministic in simulated time)
    assert _run(MarkerScene(MarkerConfig(publish_period_s=1.0)), 50) == [0, 12, 23, 34, 45]


def test_path_spacing_hazards_and_landmark_ellipses() -> None:
    scene = MarkerScene(MarkerConfig(path_spacing_m=1 / 16), landmarks_true=[(1.0, 1.1)],
                        rough_regions=[(0.3, 0.0, 0.5)], start=(0.0, 0.0), goal=(2.0, 0.0))
    _run(scene, 31, detected={10, 11, 12, 13, 14, 15, 16, 20, 21})
    # 1/64 m per step (exact in binary), a point every 1/16 m: every 4th step
    assert [p[0] for p in scene.est_path.points] == [k / 64 for k in range(0, 31, 4)]
    assert scene.hazard_onsets == [(10 / 64, 0.0), (20 / 64, 0.0)]
    s = scene.scenes()
    assert set(s) == {'map', 'landmarks', 'hazards', 'path'}
    for markers in s.values():  # every scene is a full state: DELETEALL first
        assert markers[0].action == DELETEALL and all(m.action == ADD for m in markers[1:])
    lm = s['landmarks']
    assert [(m.ns, m.type) for m in lm[1:]] == [
        ('landmarks/estimate', SPHERE),
        ('landmarks/covariance', LINE_STRIP),
    ]
    k = ellipse_scale(0.95)
    ys = [p[1] for p in lm[2].points]
    assert max(ys) == pytest.approx(1.0 + 0.2 * k)  # sigma_y = 0.2 m
    hz = s['hazards']
    assert [m.ns for m in hz[1:]] == [
        'hazards/detected',
        'hazards/detected',
        'hazards/detected_path',
        'hazards/detected_path',
    ]
    assert (hz[1].x_m, hz[1].y_m) == (10 / 64, 0.0)
    # the path while detected: spaced path points, then the last detected pose
    assert [p[0] for p in hz[3].points] == [10 / 64, 12 / 64, 16 / 64]
    assert [p[0] for p in hz[4].points] == [20 / 64, 21 / 64]
    mp = {m.ns: m for m in s['map'][1:]}
    assert mp['map/rough_regions'].type == CYLINDER and mp['map/rough_regions'].scale[0] == 1.0
    ring = mp['map/goal_tolerance'].points
    assert all(math.hypot(x - 2.0, y) == pytest.approx(0.1) for x, y, _ in ring)
    # guidance's hazards replace the detection onsets once published
    scene.external_hazards = [(5.0, 5.0)]
    assert [(m.x_m, m.y_m) for m in scene.hazard_markers() if m.ns == 'hazards/detected'] == [
        (5.0, 5.0)
    ]


def test_no_covariance_no_ellipse() -> None:
    scene = MarkerScene(MarkerConfig())
    _run(scene, 3, covs=False)
    assert [m.ns for m in scene.landmark_markers()[1:]] == ['landmarks/estimate']


def test_marker_core_does_not_import_rclpy() -> None:
    import subprocess
    import sys
    code = ('import sys, rover_bringup.markers\n'
            "print(any(k == 'rclpy' or k.startswith('rclpy.') for k in sys.modules))\n")
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == 'False', out.stderr


def test_marker_node_draws_ellipses_only_while_its_ekf_copy_agrees() -> None:
    """The marker node's landmark ellipses are the SLAM covariances.

    The node's own EKF copy (same core, same slam.* parameters) gives the landmark
    covariances; a /slam/pose it does not reproduce (other parameters) gets no ellipses.
    """
    import rclpy
    from rclpy.context import Context
    from rclpy.parameter import Parameter

    from rover_bringup.markers_node import MarkersNode, slam_values
    from rover_slam.settings import apply_scenario, build_slam
    from rover_slam.stepper import slam_step
    ctx = Context()
    rclpy.init(context=ctx)
    node = MarkersNode(context=ctx, parameter_overrides=[Parameter('publish_period_s', value=0.09),
                                                     Parameter('slam.confirm_sightings', value=1)])
    sent: dict[str, list] = {}
    for scene, pub in node.pubs.items():
        pub.publish = lambda msg, _s=scene: sent.setdefault(_s, []).append(msg)  # type: ignore[method-assign]
    try:
        twin = build_slam(apply_scenario(slam_values(node.values)))
        obs = [(1.0, 0.25)]
        slam_step(twin, previous_odometry=None, dt_s=1.0, observations=obs)
        pose = (float(twin.pose[0]), float(twin.pose[1]), float(twin.pose[2]))
        lms = [tuple(map(float, p)) for p in twin.landmarks]
        node.step(0, {'odometry': (0.0, 0.0), 'detections': obs, 'pose': pose, 'landmarks': lms,
                      'rough': False})
        ns = [m.ns for m in sent['landmarks'][-1].markers]
        assert (
            ns == ['landmarks', 'landmarks/estimate', 'landmarks/covariance']
            and node.slam_disagrees == 0
        )
        # the ellipse is the one of the twin's landmark covariance (95 %)
        cov = twin.landmark_covs[0]
        ring = sent['landmarks'][-1].markers[2].points
        inv = np.linalg.inv(cov)
        for p in ring:
            d = np.array([p.x - lms[0][0], p.y - lms[0][1]])
            assert d @ inv @ d == pytest.approx(ellipse_scale(0.95) ** 2, rel=1e-9)
        # a SLAM node with other parameters: its pose is not reproduced -> no ellipses
        node.step(
            90_000_000,
            {
                'odometry': (0.0, 0.0),
                'detections': obs,
                'pose': (pose[0] + 0.01, pose[1], pose[2]),
                'landmarks': lms,
                'rough': True,
            },
        )
        ns = [m.ns for m in sent['landmarks'][-1].markers]
        assert ns == ['landmarks', 'landmarks/estimate'] and node.slam_disagrees == 1
        assert [m.ns for m in sent['hazards'][-1].markers] == ['hazards', 'hazards/detected']
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
