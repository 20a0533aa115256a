"""Offline replay: a recorded lockstep run's inputs through one real node reproduce its outputs."""
from __future__ import annotations

import os

from support.domains import session_domain

# DDS isolation before any rclpy context exists (Fast DDS accepts domain ids up to 232).
os.environ['ROS_DOMAIN_ID'] = str(session_domain(200, 33, 16))  # per xdist worker
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'

import subprocess  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any, Callable  # noqa: E402

import pytest  # noqa: E402
import yaml  # noqa: E402
from rclpy.serialization import deserialize_message, serialize_message  # noqa: E402

from rover_bringup import replay_offline  # noqa: E402
from rover_bag import BagMessage, BagReader, BagWriter, TopicInfo, get_message_class  # noqa: E402
from rover_bringup.config import default_config_path  # noqa: E402
from rover_bringup.replay_offline import NODES, replay  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
from support.short_run import SHORT_SCENARIO  # noqa: E402,F401 - run_bag's scenario (conftest)


def copy_bag(src: Path, dst: Path, *, keep_metadata: bool = True,
             transform: Callable[[BagMessage], bytes | None] | None = None) -> Path:
    """Copy a bag; ``transform`` may change a message's bytes or drop it (None)."""
    with BagReader(src) as r, BagWriter(dst) as w:
        for t in r.info.topics:
            w.add_topic(
                TopicInfo(
                    name=t.name,
                    type=t.type,
                    offered_qos_profiles=t.offered_qos_profiles,
                    type_description_hash=t.type_description_hash,
                )
            )
        meta = r.metadata('rover_run')
        if keep_metadata and meta is not None:
            w.add_metadata('rover_run', meta)
        for m in r.messages():
            data = transform(m) if transform is not None else m.data
            if data is not None:
                w.write(
                    m.topic, data, log_time_ns=m.log_time_ns, publish_time_ns=m.publish_time_ns
                )
    return dst


def _stamp_s(m: BagMessage) -> float:
    msg = deserialize_message(m.data, get_message_class(m.type))
    return msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec


@pytest.mark.parametrize('node', sorted(NODES))
def test_replay_of_every_node_is_identical(run_bag: Path, node: str) -> None:
    report = replay(run_bag, node)
    assert report.identical, report.format()
    assert 'rover_run' in report.context_source
    for c in report.outputs.values():
        assert c.compared == 201 and c.missing == 0 and c.extra == 0 and c.max_abs_diff == 0.0
    assert all(n == 201 for n in report.inputs.values())
    assert not report.stalled and not report.dropped_by_node


@pytest.mark.parametrize('node', ['ekf_slam', 'dac_observer'])
def test_cli_exit_0_when_identical(
    run_bag: Path, node: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert replay_offline.main([str(run_bag), '--node', node]) == 0
    out = capsys.readouterr().out
    assert 'result: IDENTICAL' in out and 'max |diff| 0' in out


def test_changed_parameter_is_reported(run_bag: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc = replay_offline.main(
        [str(run_bag), '--node', 'dac_observer', '--set', 'dac_observer.observer_r=2.0']
    )
    out = capsys.readouterr().out
    assert rc == 1 and 'result: DIFFERENT' in out
    assert 'worst: accel.linear.x' in out or 'worst: accel.angular.z' in out


def test_changed_params_file_is_reported(run_bag: Path, tmp_path: Path) -> None:
    doc = yaml.safe_load(default_config_path('params.yaml').read_text())
    doc['ekf_slam']['ros__parameters']['odometry_noise_std'] = [0.004, 0.01]
    params = tmp_path / 'tampered.yaml'
    params.write_text(yaml.safe_dump(doc))
    report = replay(run_bag, 'ekf_slam', params=params)
    assert not report.identical
    pose = report.outputs['/slam/pose']
    assert pose.compared == 201 and pose.missing == 0 and pose.max_abs_diff > 0
    assert any(k.startswith('pose.covariance') for k in pose.field_max)
    assert report.context_source.startswith(f'params {params}')


def test_tampered_input_is_reported(
    run_bag: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    def nudge(m: BagMessage) -> bytes | None:
        if m.topic == '/rover/odometry' and abs(_stamp_s(m) - 4.5) < 1e-6:
            msg = deserialize_message(m.data, get_message_class(m.type))
            msg.twist.linear.x += 1e-3
            return serialize_message(msg)
        return m.data
    bag = copy_bag(run_bag, tmp_path / 'nudged.mcap', transform=nudge)
    assert replay_offline.main([str(bag), '--node', 'ekf_slam']) == 1
    out = capsys.readouterr().out
    assert 'result: DIFFERENT' in out and 'missing    0' in out
    report = replay(bag, 'dac_observer')
    assert not report.identical
    first_diff = report.outputs['/observer/disturbance'].worst_stamp_s
    assert first_diff is not None and first_diff > 4.5


def test_bag_without_metadata_uses_the_given_files(run_bag: Path, tmp_path: Path) -> None:
    bag = copy_bag(run_bag, tmp_path / 'bare.mcap', keep_metadata=False)
    scenario = tmp_path / 'short.yaml'
    scenario.write_text(SHORT_SCENARIO)
    report = replay(bag, 'range_bearing_sensor', scenario=scenario)
    assert report.identical, report.format()
    # without it, the package's paper scenario has other landmarks: the detections differ
    report = replay(bag, 'range_bearing_sensor')
    assert not report.identical and '(default)' in report.context_source


def test_sensor_replay_needs_the_run_from_step_0(run_bag: Path, tmp_path: Path) -> None:
    bag = copy_bag(
        run_bag,
        tmp_path / 'late.mcap',
        transform=lambda m: (
            None if m.topic == '/rover/ground_truth' and _stamp_s(m) < 0.5 else m.data
        ),
    )
    report = replay(bag, 'range_bearing_sensor')
    det = report.outputs['/rover/landmark_detections']
    assert not report.identical and det.missing == 6 and det.max_abs_diff > 0


def _one_error_line(capsys: pytest.CaptureFixture[str], rc: int) -> str:
    out = capsys.readouterr()
    assert rc == 2, out
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith('replay_offline: error: '), out.err
    assert 'Traceback' not in out.err
    return lines[0]


def test_error_paths(run_bag: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    main = replay_offline.main
    assert 'cannot open' in _one_error_line(
        capsys, main([str(tmp_path / 'x.mcap'), '--node', 'ekf_slam'])
    )
    junk = tmp_path / 'junk.mcap'
    junk.write_bytes(b'\x00' * 100)
    assert 'not an MCAP' in _one_error_line(capsys, main([str(junk), '--node', 'ekf_slam']))
    no_thrust = copy_bag(run_bag, tmp_path / 'no_thrust.mcap',
                         transform=lambda m: None if m.topic == '/control/thrust' else m.data)
    line = _one_error_line(capsys, main([str(no_thrust), '--node', 'dac_observer']))
    assert '/control/thrust' in line and 'dac_observer' in line
    line = _one_error_line(
        capsys, main([str(run_bag), '--node', 'ekf_slam', '--set', 'ekf_slam.nope=1'])
    )
    assert 'nope' in line
    bad = tmp_path / 'bad_slam.yaml'
    doc: dict[str, Any] = yaml.safe_load(default_config_path('params.yaml').read_text())
    doc['ekf_slam']['ros__parameters']['initial_pose'] = [1.0, 2.0]
    bad.write_text(yaml.safe_dump(doc))
    assert 'initial_pose' in _one_error_line(
        capsys, main([str(run_bag), '--node', 'ekf_slam', '--params', str(bad), '--scenario', ''])
    )
    with pytest.raises(SystemExit):
        main([str(run_bag), '--node', 'simulator'])


def test_cli_in_a_fresh_process(run_bag: Path) -> None:
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join(
        str(p) for p in sorted((REPO / 'src').iterdir()) if p.is_dir()
    )
    proc = subprocess.run(
        [
            sys.executable,
            '-m',
            'rover_bringup.replay_offline',
            str(run_bag),
            '--node',
            'dac_observer',
        ],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert 'result: IDENTICAL' in proc.stdout
