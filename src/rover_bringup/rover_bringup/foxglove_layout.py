"""The committed Foxglove layout (``config/foxglove_layout.json``), built with foxglove-sdk.

    python -m rover_bringup.foxglove_layout [--out src/rover_bringup/config/foxglove_layout.json]

Left: the 3D panel in the ``map`` frame, seen from above -- the /viz/* marker scenes (map,
SLAM landmarks with covariance ellipses, detected hazards, driven path) and /slam/pose with
its covariance. Right, three plots against the messages' header stamps (simulated time):

* rough-terrain detection: |ẑ_t1| (``/observer/rough_terrain.vector.y``) against the
  threshold z̄_t1 (``.vector.z``, eq. 36 / Table V) and the detection flag (``.vector.x``);
* speed: true forward speed ẋ_b, odometry speed and the guidance's commanded velocity
  components (eqs. 23-26);
* thrust: U_c = F1 + F2 (``/control/thrust.wrench.force.x``, eq. 13) and the yaw torque
  (``.wrench.torque.z`` = −M_c, eq. 19).

The same layout works live (``launcher --foxglove``) and on a recorded bag. A test checks
that the committed file is what this module builds.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import foxglove.layouts as fl

from rover_bringup.markers import VIZ_TOPICS
from rover_common import graph

LAYOUT_PATH = Path(__file__).resolve().parent.parent / 'config' / 'foxglove_layout.json'


def _series(key: str, path: str, label: str, color: str) -> fl.PlotSeries:
    """Return a plot series of field ``path`` of graph topic ``key`` (by its header stamp)."""
    return fl.PlotSeries(value=f'{graph.default_name(key)}.{path}', label=label, color=color,
                         enabled=True, timestamp_method='headerStamp')


def build_layout() -> fl.Layout:
    """Build the layout: the 3D scene beside detection, speed and thrust plots."""
    topics: dict[str, Any] = {t: fl.BaseRendererRosMarkerTopicSettings(visible=True)
                              for t in VIZ_TOPICS}
    topics[graph.default_name('slam_pose')] = fl.BaseRendererPoseTopicSettings(
        visible=True, type='arrow', show_covariance=True, color='#3366ffff',
        covariance_color='#3366ff40')
    three_d = fl.ThreeDeePanel(title='Run (map frame)', config=fl.ThreeDeeConfig(
        follow_tf='map', fixed_frame='map', follow_mode='follow-none', topics=topics,
        camera_state=fl.ThreeDeeCameraState(perspective=False, distance=9.0, phi=0.0,
                                            theta_offset=0.0, target_offset=(4.5, 3.8, 0.0))))
    detection = fl.PlotPanel(title='Rough terrain: |z_t1 hat| vs threshold',
                             config=fl.PlotConfig(paths=[
        _series('rough_terrain', 'vector.y', '|z_t1 hat| [m/s^2]', '#ff7f0e'),
        _series('rough_terrain', 'vector.z', 'threshold z_t1 bar [m/s^2]', '#d62728'),
        _series('rough_terrain', 'vector.x', 'detected (1/0)', '#7f7f7f'),
    ]))
    speed = fl.PlotPanel(title='Speed', config=fl.PlotConfig(paths=[
        _series('ground_truth_twist', 'twist.linear.x', 'true x_b dot [m/s]', '#2ca02c'),
        _series('odometry', 'twist.linear.x', 'odometry V [m/s]', '#1f77b4'),
        _series('velocity', 'twist.linear.x', 'command v_x [m/s]', '#9467bd'),
        _series('velocity', 'twist.linear.y', 'command v_y [m/s]', '#8c564b'),
    ]))
    thrust = fl.PlotPanel(title='Thrust', config=fl.PlotConfig(paths=[
        _series('thrust', 'wrench.force.x', 'U_c = F1 + F2 [N]', '#1f77b4'),
        _series('thrust', 'wrench.torque.z', '-M_c [N m]', '#ff7f0e'),
    ]))
    plots = fl.SplitContainer(
        direction='column',
        items=[
            fl.SplitItem(content=detection),
            fl.SplitItem(content=speed),
            fl.SplitItem(content=thrust),
        ],
    )
    return fl.Layout(content=fl.SplitContainer(direction='row', items=[
        fl.SplitItem(proportion=3, content=three_d), fl.SplitItem(proportion=2, content=plots)]))


def layout_json() -> str:
    """Return the layout as indented JSON (stable key order, as committed)."""
    return json.dumps(json.loads(build_layout().to_json()), indent=2) + '\n'


def main(argv: list[str] | None = None) -> int:
    """Write the layout JSON (command line)."""
    ap = argparse.ArgumentParser(
        prog='foxglove_layout', description='Write the Foxglove layout JSON.'
    )
    ap.add_argument('--out', default=str(LAYOUT_PATH))
    args = ap.parse_args(argv)
    Path(args.out).write_text(layout_json())
    print(args.out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
