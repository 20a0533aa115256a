"""Bag layer without DDS: schema text, file layout as rosbag2 writes it, reader errors."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from geometry_msgs.msg import PoseArray, PoseStamped
from mcap.reader import make_reader
from mcap.records import Chunk, MessageIndex
from mcap.stream_reader import StreamReader
from mcap_ros2.decoder import DecoderFactory
from rclpy.serialization import serialize_message

from rover_bag.qos import QosProfile, qos_profiles_from_yaml, qos_profiles_to_yaml
from rover_bag.reader import BagError, BagReader, decode
from rover_bag.schema import DELIMITER, message_definition, type_hash
from rover_bag.writer import BagWriter, TopicInfo, WriterError, WriterOptions

SEP = '=' * 80


def _pose(i: int) -> PoseStamped:
    msg = PoseStamped()
    msg.header.stamp.sec = 100 + i
    msg.header.stamp.nanosec = 7 * i
    msg.header.frame_id = f'map{i}'
    msg.pose.position.x = 0.5 * i
    msg.pose.position.y = -1.25 * i
    msg.pose.orientation.w = 1.0
    return msg


def _write_bag(path: Path, n: int = 200, *, chunk_size: int = 2048) -> list[PoseStamped]:
    msgs = [_pose(i) for i in range(n)]
    qos = QosProfile(history='unknown', depth=0, reliability='best_effort', durability='volatile',
                     deadline_ns=9223372036854775807, lifespan_ns=9223372036854775807,
                     liveliness='automatic', liveliness_lease_duration_ns=9223372036854775807)
    with BagWriter(path, options=WriterOptions(chunk_size=chunk_size)) as writer:
        writer.add_topic(TopicInfo(name='/pose', type='geometry_msgs/msg/PoseStamped',
                                   offered_qos_profiles=(qos,)))
        writer.add_topic(TopicInfo(name='/poses', type='geometry_msgs/PoseArray'))
        for i, msg in enumerate(msgs):
            writer.write('/pose', serialize_message(msg), log_time_ns=1_000_000_000 + i * 1000,
                         publish_time_ns=999_000_000 + i * 1000)
        writer.write('/poses', serialize_message(PoseArray(poses=[m.pose for m in msgs[:3]])),
                     log_time_ns=1_000_000_000 + n * 1000)
    return msgs


@pytest.fixture
def bag(tmp_path: Path) -> tuple[Path, list[PoseStamped]]:
    path = tmp_path / 'b.mcap'
    return path, _write_bag(path)


def test_schema_text_has_dependencies_once_like_rosbag2() -> None:
    text = message_definition('geometry_msgs/msg/PoseStamped')
    head, *sections = text.split('\n' + DELIMITER)
    assert head == (Path(_share('geometry_msgs')) / 'msg' / 'PoseStamped.msg').read_text()
    names = [s.split('\n', 1)[0] for s in sections]
    assert all(n.startswith('MSG: ') for n in names)
    # depth-first, sorted, each dependency exactly once; comments kept
    assert names == ['MSG: geometry_msgs/Pose', 'MSG: geometry_msgs/Point',
                     'MSG: geometry_msgs/Quaternion', 'MSG: std_msgs/Header',
                     'MSG: builtin_interfaces/Time']
    assert text.count(SEP) == 5 and '# Standard metadata' in text
    pose_array = message_definition('geometry_msgs/PoseArray')
    assert pose_array.count('MSG: geometry_msgs/Pose\n') == 1
    assert pose_array.count('MSG: std_msgs/Header\n') == 1


def test_type_hash_matches_installed_type_description() -> None:
    doc = json.loads((Path(_share('geometry_msgs')) / 'msg' / 'PoseStamped.json').read_text())
    assert type_hash('geometry_msgs/msg/PoseStamped') == doc['type_hashes'][0]['hash_string']
    assert re.fullmatch(r'RIHS01_[0-9a-f]{64}', type_hash('rosgraph_msgs/msg/Clock'))
    assert type_hash('no_such_pkg/msg/X') == ''


def test_file_layout_matches_rosbag2(bag: tuple[Path, list[PoseStamped]]) -> None:
    path, msgs = bag
    with open(path, 'rb') as f:
        reader = make_reader(f)
        header = reader.get_header()
        assert header.profile == 'ros2' and header.library.startswith('rover_bag')
        summary = reader.get_summary()
        assert summary is not None and summary.statistics is not None
        schemas = {s.name: s for s in summary.schemas.values()}
        assert set(schemas) == {'geometry_msgs/msg/PoseStamped', 'geometry_msgs/msg/PoseArray'}
        assert {s.encoding for s in schemas.values()} == {'ros2msg'}
        assert 'MSG: std_msgs/Header' in schemas['geometry_msgs/msg/PoseStamped'].data.decode()
        channels = {c.topic: c for c in summary.channels.values()}
        assert {c.message_encoding for c in channels.values()} == {'cdr'}
        for c in channels.values():
            assert set(c.metadata) == {'offered_qos_profiles', 'topic_type_hash'}
            assert re.fullmatch(r'RIHS01_[0-9a-f]{64}', c.metadata['topic_type_hash'])
        qos_yaml = channels['/pose'].metadata['offered_qos_profiles']
        assert qos_yaml.startswith('- history: unknown\n  depth: 0\n  reliability: best_effort\n')
        assert 'deadline:\n    sec: 9223372036\n    nsec: 854775807' in qos_yaml
        assert channels['/poses'].metadata['offered_qos_profiles'] == '[]'
        stats = summary.statistics
        assert stats.message_count == len(msgs) + 1 and stats.chunk_count > 5
        assert stats.message_start_time == 1_000_000_000
        assert len(summary.chunk_indexes) == stats.chunk_count
        assert {ci.compression for ci in summary.chunk_indexes} == {'zstd'}
        assert all(ci.message_index_offsets for ci in summary.chunk_indexes)
        meta = [m for m in reader.iter_metadata() if m.name == 'rosbag2']
        assert len(meta) == 1 and set(meta[0].metadata) == {'serialized_metadata'}
        info = yaml.safe_load(meta[0].metadata['serialized_metadata'])
        f.seek(0)
        decoded = [d for _, _, _, d in make_reader(f, decoder_factories=[DecoderFactory()])
                   .iter_decoded_messages(topics=['/pose'])]
    assert info['version'] == 9 and info['storage_identifier'] == 'mcap'
    assert info['message_count'] == len(msgs) + 1
    assert info['starting_time'] == {'nanoseconds_since_epoch': 1_000_000_000}
    assert info['duration'] == {'nanoseconds': len(msgs) * 1000}
    assert info['relative_file_paths'] == ['b.mcap'] and info['ros_distro']
    topics = {t['topic_metadata']['name']: t for t in info['topics_with_message_count']}
    assert topics['/pose']['message_count'] == len(msgs)
    assert topics['/pose']['topic_metadata']['offered_qos_profiles'][0]['reliability'] == \
        'best_effort'
    assert topics['/pose']['topic_metadata']['type'] == 'geometry_msgs/msg/PoseStamped'
    assert [d.header.frame_id for d in decoded] == [m.header.frame_id for m in msgs]
    assert [d.pose.position.y for d in decoded] == [m.pose.position.y for m in msgs]
    # message index records follow every chunk
    records = list(StreamReader(str(path), emit_chunks=True).records)
    assert any(isinstance(r, Chunk) for r in records)
    assert any(isinstance(r, MessageIndex) for r in records)


def test_reader_round_trip_and_recovery_mode(bag: tuple[Path, list[PoseStamped]]) -> None:
    path, msgs = bag
    with BagReader(path) as reader:
        info = reader.info
        assert not info.recovered and info.message_count == len(msgs) + 1
        assert info.rosbag2_metadata is not None and info.rosbag2_metadata['version'] == 9
        pose = info.topic('/pose')
        assert pose.message_count == len(msgs) and pose.offered_qos_profiles[0].depth == 0
        got = list(reader.messages(['/pose']))
        assert [decode(m) for m in got] == msgs
        assert got[0].publish_time_ns == 999_000_000 and got[0].log_time_ns == 1_000_000_000
        assert len(list(reader.messages(start_ns=1_000_000_000 + 150 * 1000))) == 51
    with BagReader(path, recover=True) as reader:
        assert reader.info.recovered and reader.info.stop_reason == ''
        assert reader.info.message_count == len(msgs) + 1
        assert [decode(m) for m in reader.messages(['/pose'])] == msgs


def test_qos_yaml_round_trip_and_legacy_ints() -> None:
    profiles = (QosProfile(), QosProfile(reliability='best_effort', durability='transient_local',
                                         lifespan_ns=10_000_000_000, depth=5))
    assert qos_profiles_from_yaml(qos_profiles_to_yaml(profiles)) == profiles
    legacy = ('- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n'
              '    sec: 2147483647\n    nsec: 4294967295\n  lifespan:\n    sec: 0\n    nsec: 0\n'
              '  liveliness: 1\n  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n'
              '  avoid_ros_namespace_conventions: false')
    (p,) = qos_profiles_from_yaml(legacy)
    assert (p.history, p.reliability, p.durability, p.liveliness) == \
        ('unknown', 'reliable', 'volatile', 'automatic')
    assert p.deadline_ns == 9223372036854775807


def test_writer_refuses_overwrite_and_unknown_types(tmp_path: Path) -> None:
    path = tmp_path / 'x.mcap'
    path.write_bytes(b'')
    with pytest.raises(WriterError, match='already exists'):
        BagWriter(path)
    with BagWriter(tmp_path / 'y.mcap') as writer:
        with pytest.raises(WriterError, match='not installed'):
            writer.add_topic(TopicInfo(name='/x', type='no_such_pkg/msg/X'))
        with pytest.raises(WriterError, match='not registered'):
            writer.write('/x', b'', log_time_ns=1)


def _bad_files(tmp_path: Path, good: Path) -> dict[str, Path]:
    data = good.read_bytes()
    files = {
        'missing': tmp_path / 'missing.mcap',
        'empty': tmp_path / 'empty.mcap',
        'not_mcap': tmp_path / 'text.mcap',
        'truncated': tmp_path / 'truncated.mcap',
        'corrupt_summary': tmp_path / 'corrupt_summary.mcap',
    }
    files['empty'].write_bytes(b'')
    files['not_mcap'].write_text('this is not a bag\n' * 20)
    files['truncated'].write_bytes(data[: len(data) // 2])
    summary = bytearray(data)
    summary[-60] ^= 0xFF  # inside the summary section, protected by the footer CRC
    files['corrupt_summary'].write_bytes(bytes(summary))
    return files


@pytest.mark.parametrize('kind, pattern', [
    ('missing', 'cannot open'), ('empty', 'empty'), ('not_mcap', 'not an MCAP file'),
    ('truncated', 'truncated.*recover'), ('corrupt_summary', 'corrupt'),
])
def test_bad_files_raise_bag_error(tmp_path: Path, bag: tuple[Path, list[PoseStamped]],
                                   kind: str, pattern: str) -> None:
    path = _bad_files(tmp_path, bag[0])[kind]
    with pytest.raises(BagError, match=pattern) as err:
        BagReader(path)
    assert '\n' not in str(err.value)


def test_corrupt_chunk_raises_bag_error_while_reading(tmp_path: Path,
                                                      bag: tuple[Path, list[PoseStamped]]) -> None:
    data = bytearray(bag[0].read_bytes())
    with open(bag[0], 'rb') as f:
        first = make_reader(f).get_summary().chunk_indexes[0]
    data[first.chunk_start_offset + first.chunk_length - 20] ^= 0xFF
    path = tmp_path / 'corrupt_chunk.mcap'
    path.write_bytes(bytes(data))
    with BagReader(path) as reader, pytest.raises(BagError, match='corrupt'):
        list(reader.messages())
    with BagReader(path, recover=True) as reader:  # recovery skips the bad chunk, reads on
        got = [decode(m) for m in reader.messages(['/pose'])]
        assert 'skipped 1 damaged span' in reader.info.stop_reason, reader.info.stop_reason
        assert reader.info.message_count == len(got) + 1  # and the /poses message
    assert 0 < len(got) < len(bag[1]) and got == bag[1][len(bag[1]) - len(got):]


def test_truncated_file_recovers_complete_chunks(tmp_path: Path,
                                                 bag: tuple[Path, list[PoseStamped]]) -> None:
    path, msgs = bag
    truncated = tmp_path / 't.mcap'
    truncated.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    with BagReader(truncated, recover=True) as reader:
        got = [decode(m) for m in reader.messages()]
        assert reader.info.recovered and 'truncated' in reader.info.stop_reason
    assert 10 < len(got) < len(msgs) and got == msgs[: len(got)]


@pytest.mark.parametrize('module', ['rover_bag', 'rover_bringup.player'])
def test_cli_reports_bad_bags_in_one_line(tmp_path: Path, bag: tuple[Path, list[PoseStamped]],
                                          module: str) -> None:
    files = _bad_files(tmp_path, bag[0])
    for kind in ('not_mcap', 'truncated'):
        proc = subprocess.run([sys.executable, '-m', module, str(files[kind])],
                              capture_output=True, text=True, timeout=30)
        assert proc.returncode != 0
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and 'error:' in lines[0] and 'Traceback' not in proc.stderr
    ok = subprocess.run([sys.executable, '-m', 'rover_bag', str(bag[0])],
                        capture_output=True, text=True, timeout=30)
    assert ok.returncode == 0 and '/pose | geometry_msgs/msg/PoseStamped | 200 msgs' in ok.stdout


def _share(package: str) -> str:
    from ament_index_python.packages import get_package_share_directory
    return get_package_share_directory(package)
