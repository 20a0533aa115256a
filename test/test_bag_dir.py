"""rosbag2 bag directories: what `ros2 bag record -s mcap -o DIR` writes, read back by `rosbags`.

The `rosbags` library (pure Python, a test dependency) reads bags the way rosbag2 does: it
opens DIR/metadata.yaml, takes the storage file from it and deserialises CDR with its own
type store. Our reader, `bag info`, figures and offline replay must accept the directory.
"""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from geometry_msgs.msg import PoseStamped
from rclpy.serialization import deserialize_message, serialize_message

from rover_bag.__main__ import format_ros2_info
from rover_bag.reader import BagError, BagReader, resolve_bag_file
from rover_bag.bag_dir import BagDirectoryWriter, bag_directory_file, open_writer
from rover_bag.writer import TopicInfo, WriterError, WriterOptions

rosbags = pytest.importorskip('rosbags')
from rosbags.rosbag2 import Reader as RosbagsReader  # noqa: E402
from rosbags.typesys import Stores, get_typestore  # noqa: E402


def _pose(i: int) -> PoseStamped:
    msg = PoseStamped()
    msg.header.stamp.sec, msg.header.stamp.nanosec = 10 + i, 250_000_000
    msg.header.frame_id = 'map'
    msg.pose.position.x, msg.pose.position.y = 0.5 * i, -0.25 * i
    msg.pose.orientation.w = 1.0
    return msg


def _write_dir(path: Path, n: int = 5, **opts: object) -> None:
    with open_writer(path, options=WriterOptions(**opts)) as w:  # type: ignore[arg-type]
        w.add_topic(TopicInfo(name='/pose', type='geometry_msgs/msg/PoseStamped'))
        for i in range(n):
            w.write(
                '/pose', serialize_message(_pose(i)), log_time_ns=(10 + i) * 10**9 + 250_000_000
            )


def test_directory_layout_and_metadata(tmp_path: Path) -> None:
    bag = tmp_path / 'my_bag'
    _write_dir(bag)
    assert sorted(p.name for p in bag.iterdir()) == ['metadata.yaml', 'my_bag_0.mcap']
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['version'] == 9 and meta['storage_identifier'] == 'mcap'
    assert meta['relative_file_paths'] == ['my_bag_0.mcap']
    assert meta['message_count'] == 5
    assert meta['starting_time'] == {'nanoseconds_since_epoch': 10_250_000_000}
    assert meta['duration'] == {'nanoseconds': 4 * 10**9}
    (topic,) = meta['topics_with_message_count']
    assert topic['message_count'] == 5 and topic['topic_metadata']['name'] == '/pose'
    # the file's own rosbag2 record carries the same bag info
    with BagReader(bag) as r:
        assert r.path == bag / 'my_bag_0.mcap'
        assert r.info.rosbag2_metadata == meta
        assert [
            deserialize_message(m.data, PoseStamped).pose.position.x for m in r.messages()
        ] == [0.0, 0.5, 1.0, 1.5, 2.0]


def test_rosbags_reads_directory(tmp_path: Path) -> None:
    bag = tmp_path / 'b'
    _write_dir(bag)
    store = get_typestore(Stores.ROS2_JAZZY)
    with RosbagsReader(bag) as r:
        assert r.message_count == 5
        assert [(c.topic, c.msgtype) for c in r.connections] == [
            ('/pose', 'geometry_msgs/msg/PoseStamped')
        ]
        got = [(t, store.deserialize_cdr(raw, c.msgtype)) for c, t, raw in r.messages()]
    assert [t for t, _ in got] == [(10 + i) * 10**9 + 250_000_000 for i in range(5)]
    assert [(m.pose.position.x, m.pose.position.y) for _, m in got] == [
        (0.5 * i, -0.25 * i) for i in range(5)
    ]
    assert all(m.header.frame_id == 'map' for _, m in got)


def test_existing_directory_refused_unless_overwrite(tmp_path: Path) -> None:
    bag = tmp_path / 'b'
    _write_dir(bag)
    with pytest.raises(WriterError, match='already exists'):
        BagDirectoryWriter(bag)
    _write_dir(bag, n=2, overwrite=True)
    with BagReader(bag) as r:
        assert r.info.message_count == 2
    (tmp_path / 'file').write_text('x')
    with pytest.raises(WriterError, match='not a directory'):
        BagDirectoryWriter(tmp_path / 'file')


def test_mcap_suffix_still_writes_one_file(tmp_path: Path) -> None:
    w = open_writer(tmp_path / 'x.mcap')
    w.close()
    assert sorted(p.name for p in tmp_path.iterdir()) == ['x.mcap']
    assert bag_directory_file(tmp_path / 'd') == tmp_path / 'd' / 'd_0.mcap'


def test_killed_directory_without_metadata_is_recovered(tmp_path: Path) -> None:
    bag = tmp_path / 'k'
    w = BagDirectoryWriter(bag, options=WriterOptions(chunk_size=64))
    w.add_topic(TopicInfo(name='/pose', type='geometry_msgs/msg/PoseStamped'))
    for i in range(20):
        w.write('/pose', serialize_message(_pose(i)), log_time_ns=i + 1)
    w.flush()  # not closed: no metadata.yaml, no summary (as after SIGKILL)
    assert not (bag / 'metadata.yaml').exists()
    assert resolve_bag_file(bag) == bag / 'k_0.mcap'
    with pytest.raises(BagError, match='recover'):
        BagReader(bag)
    with BagReader(bag, recover=True) as r:
        assert r.info.message_count == 20
    w.close()


def test_bad_directories_have_clear_errors(tmp_path: Path) -> None:
    empty = tmp_path / 'empty'
    empty.mkdir()
    with pytest.raises(BagError, match='without metadata.yaml and with 0 .mcap'):
        BagReader(empty)
    bag = tmp_path / 'split'
    _write_dir(bag)
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())
    meta['rosbag2_bagfile_information']['relative_file_paths'] = ['split_0.mcap', 'split_1.mcap']
    (bag / 'metadata.yaml').write_text(yaml.safe_dump(meta))
    with pytest.raises(BagError, match='2 storage files'):
        BagReader(bag)
    (bag / 'metadata.yaml').write_text('rosbag2_bagfile_information: [')
    with pytest.raises(BagError, match='not valid YAML'):
        BagReader(bag)


def test_info_text_is_ros2_bag_info(tmp_path: Path) -> None:
    """The Jazzy `ros2 bag info` layout, byte for byte, with hand-made metadata."""
    meta = {
        'storage_identifier': 'mcap', 'ros_distro': 'jazzy', 'relative_file_paths': ['b_0.mcap'],
        'starting_time': {'nanoseconds_since_epoch': 1_700_000_000_000_000_007},
        'duration': {'nanoseconds': 2_500_000_000}, 'message_count': 12,
        'topics_with_message_count': [
            {'topic_metadata': {'name': '/a', 'type': 'std_msgs/msg/String',
                                'serialization_format': 'cdr'}, 'message_count': 10},
            {'topic_metadata': {'name': '/b', 'type': 'geometry_msgs/msg/Twist',
                                'serialization_format': 'cdr'}, 'message_count': 2}]}
    start = time.localtime(1_700_000_000)
    end = time.localtime(1_700_000_002)
    day = time.strftime('%b %e %Y', start)
    expected = (
        '\n'
        'Files:             b_0.mcap\n'
        'Bag size:          1.5 KiB\n'
        'Storage id:        mcap\n'
        'ROS Distro:        jazzy\n'
        'Duration:          2.500000000s\n'
        f"Start:             {day} {time.strftime('%H:%M:%S', start)}.000000007 "
        '(1700000000.000000007)\n'
        f"End:               {time.strftime('%b %e %Y', end)} {time.strftime('%H:%M:%S', end)}"
        '.500000007 (1700000002.500000007)\n'
        'Messages:          12\n'
        'Topic information: Topic: /a | Type: std_msgs/msg/String | Count: 10 | '
        'Serialization Format: cdr\n'
        '                   Topic: /b | Type: geometry_msgs/msg/Twist | Count: 2 | '
        'Serialization Format: cdr\n'
        'Service:           0\n'
        'Service information: \n')
    assert format_ros2_info(meta, 1536) == expected
    assert format_ros2_info(meta, 1023).split('\n')[2] == 'Bag size:          1023 B'


def test_info_cli_on_directory_and_file(tmp_path: Path) -> None:
    bag = tmp_path / 'b'
    _write_dir(bag)
    size = sum(f.stat().st_size for f in bag.iterdir())
    run = [sys.executable, '-m', 'rover_bag', 'info']
    out = subprocess.run(run + [str(bag)], capture_output=True, text=True, check=True).stdout
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert out == format_ros2_info(meta, size)
    assert 'Files:             b_0.mcap\n' in out
    assert 'Topic: /pose | Type: geometry_msgs/msg/PoseStamped | Count: 5 | ' in out
    out_file = subprocess.run(run + [str(bag / 'b_0.mcap')], capture_output=True, text=True,
                              check=True).stdout
    # a single file: the same text but its path and size (rosbag2's MCAP plugin)
    assert out_file.split('\n')[3:] == out.split('\n')[3:]
    assert f'Files:             {bag / "b_0.mcap"}\n' in out_file
    bad = subprocess.run(run + [str(tmp_path / 'nope')], capture_output=True, text=True)
    assert bad.returncode == 1 and 'does not exist' in bad.stderr and 'Traceback' not in bad.stderr
    verify = subprocess.run([sys.executable, '-m', 'rover_bag', str(bag), '--verify'],
                            capture_output=True, text=True)
    assert verify.returncode == 0 and 'Messages:     5' in verify.stdout


def test_recorded_graph_directory(tmp_path: Path) -> None:
    """A graph run recorded to a directory is read by rosbags, figures and replay.

    A graph run recorded to a directory: rosbags reads every message, the counts agree
    with metadata.yaml, decoded values agree with ours, and figures and the offline replay
    take the directory.
    """
    from support.short_run import SHORT_SCENARIO

    from rover_bringup.figures import make_figures
    from rover_bringup.config import default_config_path
    from support.graph_helpers import record_graph_run
    from rover_bringup.replay_offline import replay
    scenario = tmp_path / 'short.yaml'
    scenario.write_text(SHORT_SCENARIO)
    bag = tmp_path / 'run'
    result = record_graph_run(bag, params=default_config_path('params.yaml'), scenario=scenario,
                              wall_timeout_s=300.0)  # a hang guard
    assert result['finished'] and result['steps'] == 201
    assert sorted(p.name for p in bag.iterdir()) == ['metadata.yaml', 'run_0.mcap']
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    per_topic = {
        t['topic_metadata']['name']: t['message_count'] for t in meta['topics_with_message_count']
    }
    assert per_topic['/slam/pose'] == 201 and sum(per_topic.values()) == meta['message_count']
    store = get_typestore(Stores.ROS2_JAZZY)
    seen: dict[str, int] = {}
    poses_rosbags = []
    with RosbagsReader(bag) as r:
        assert r.message_count == meta['message_count']
        for c, _t, raw in r.messages():
            msg = store.deserialize_cdr(raw, c.msgtype)
            seen[c.topic] = seen.get(c.topic, 0) + 1
            if c.topic == '/slam/pose':
                p = msg.pose.pose.position
                poses_rosbags.append((msg.header.stamp.sec, msg.header.stamp.nanosec, p.x, p.y,
                                      tuple(msg.pose.covariance)))
    assert seen == per_topic
    from geometry_msgs.msg import PoseWithCovarianceStamped
    with BagReader(bag) as ours:
        poses_ours = []
        for m in ours.messages(['/slam/pose']):
            msg = deserialize_message(m.data, PoseWithCovarianceStamped)
            p = msg.pose.pose.position
            poses_ours.append((msg.header.stamp.sec, msg.header.stamp.nanosec, p.x, p.y,
                               tuple(msg.pose.covariance)))
    assert poses_rosbags == poses_ours
    written, _notes = make_figures(bag, out_dir=tmp_path / 'fig', dpi=40)
    assert written and all(Path(w).stat().st_size > 0 for w in written)
    report = replay(bag, 'dac_observer')
    assert report.identical, report.format()
    assert all(c.compared == 201 for c in report.outputs.values())
