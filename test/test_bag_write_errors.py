"""A recording that cannot be written: the first error is kept, the losses are exact, no debris.

A full disk is a sink that takes so many bytes and then raises ENOSPC (partway through a
write, as a kernel does), injected in place of the writer's file sink; a real file size limit
(RLIMIT_FSIZE, EFBIG) runs in a child process. What the writer kept must be exactly what a
recovery scan reads: its counts plus its losses are what it was given, per topic.
"""

from __future__ import annotations

import errno
import json
import os
import struct
import subprocess
import sys
import tempfile
import textwrap
import uuid
from pathlib import Path
from typing import Iterator

import pytest
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import UInt32

from rover_bag import writer as writer_mod
from rover_bag.reader import BagError, BagReader
from rover_bag.recorder import Recorder, RecorderError, RecorderOptions
from rover_bag.bag_dir import BagDirectoryWriter
from rover_bag.writer import BagWriter, TopicInfo, WriterError, WriterOptions
from support.bag_fixtures import RosTestEnv, ros_test_env

SMALL_CHUNKS = WriterOptions(chunk_size=1024, compression='none', flush_interval_s=None)
TOPICS = ('/a', '/b')
ENOSPC_TEXT = os.strerror(errno.ENOSPC)


class _FullDisk(writer_mod._Sink):
    """A sink on a disk with ``room`` bytes free (a class attribute, changeable mid-run)."""

    room = 0

    def write(self, data: bytes | bytearray | memoryview) -> int:
        view = memoryview(data)
        left = type(self).room - self.tell()
        if len(view) > left:
            if left > 0:
                super().write(view[:left])  # a partial write, then the error
            raise OSError(errno.ENOSPC, ENOSPC_TEXT)
        return super().write(view)


@pytest.fixture
def full_disk(monkeypatch: pytest.MonkeyPatch) -> type[_FullDisk]:
    sink = type('FullDisk', (_FullDisk,), {'room': 0})
    monkeypatch.setattr(writer_mod, '_Sink', sink)
    return sink


def _cdr(i: int) -> bytes:
    return b'\x00\x01\x00\x00' + struct.pack('<I', i)  # std_msgs/UInt32, little-endian CDR


def _write(w: BagWriter, n: int) -> dict[str, int]:
    for name in TOPICS:
        w.add_topic(TopicInfo(name=name, type='std_msgs/msg/UInt32'))
    sent = dict.fromkeys(TOPICS, 0)
    for i in range(n):
        topic = TOPICS[i % 2]
        w.write(topic, _cdr(i), log_time_ns=1_000 + i)
        sent[topic] += 1
    return sent


def _recovered(path: Path) -> tuple[dict[str, int], list[int], str]:
    with BagReader(path, recover=True) as r:
        values = [struct.unpack_from('<I', m.data, 4)[0] for m in r.messages()]
        return ({t.name: t.message_count for t in r.info.topics if t.message_count},
                values, r.info.stop_reason)


def test_full_disk_keeps_the_first_error_and_counts_exactly(tmp_path: Path,
                                                            full_disk: type[_FullDisk]) -> None:
    full_disk.room = 20_000
    path = tmp_path / 'full.mcap'
    w = BagWriter(path, options=SMALL_CHUNKS)
    sent = _write(w, 2000)  # about 70 kB: the disk is full after a third of it; nothing raises
    w.close()
    assert w.write_error == f'cannot write to {path}: {ENOSPC_TEXT}'
    kept, lost = w.counts(), w.lost_counts()
    assert all(kept[t] + lost[t] == sent[t] for t in TOPICS) and w.lost_messages > 1000
    assert path.stat().st_size <= full_disk.room
    with pytest.raises(BagError, match='not closed'):
        BagReader(path)
    counts, values, stop = _recovered(path)
    assert counts == kept  # what --recover finds is exactly what the writer says it kept
    assert values == list(range(len(values)))  # a prefix: nothing after the error got in
    assert stop == 'end of file without a summary (truncated)'  # the partial chunk was cut


def test_leaving_a_with_block_raises_once(tmp_path: Path, full_disk: type[_FullDisk]) -> None:
    full_disk.room = 5_000
    with pytest.raises(WriterError) as info:
        with BagWriter(tmp_path / 'w.mcap', options=SMALL_CHUNKS) as w:
            _write(w, 500)
    text = str(info.value)
    assert '\n' not in text and text.startswith(f'cannot write to {tmp_path / "w.mcap"}: ')
    assert text.endswith(f'({w.lost_messages} messages lost)')


def test_full_disk_while_finalising_keeps_every_message(tmp_path: Path,
                                                        full_disk: type[_FullDisk]) -> None:
    full_disk.room = 10**9
    path = tmp_path / 'fin.mcap'
    w = BagWriter(path, options=SMALL_CHUNKS)
    sent = _write(w, 400)
    w.flush()
    full_disk.room = path.stat().st_size + 10  # the summary does not fit
    w.close()
    assert w.write_error is not None and w.lost_messages == 0
    assert _recovered(path)[0] == sent == w.counts()


def test_full_disk_in_a_bag_directory(tmp_path: Path, full_disk: type[_FullDisk]) -> None:
    full_disk.room = 20_000
    bag = tmp_path / 'dir'
    w = BagDirectoryWriter(bag, options=SMALL_CHUNKS)
    sent = _write(w, 2000)
    w.close()
    assert w.write_error is not None and not (bag / 'metadata.yaml').exists()
    counts, _, _ = _recovered(bag)  # the directory's one .mcap file
    assert counts == w.counts() and sum(counts.values()) + w.lost_messages == sum(sent.values())


def test_full_disk_at_open_leaves_nothing(tmp_path: Path, full_disk: type[_FullDisk]) -> None:
    target = tmp_path / 'new' / 'sub' / 'x.mcap'
    with pytest.raises(WriterError) as info:
        BagWriter(target)
    assert str(info.value) == f'cannot create {target}: {ENOSPC_TEXT}'
    assert not (tmp_path / 'new').exists()  # no 0-byte file, and no directories made for it
    with pytest.raises(WriterError, match=f'cannot create .*: {ENOSPC_TEXT}'):
        BagDirectoryWriter(tmp_path / 'bagdir')
    assert not (tmp_path / 'bagdir').exists()
    assert list(tmp_path.iterdir()) == []


def test_unwritable_path_is_one_clean_error(tmp_path: Path) -> None:
    blocker = tmp_path / 'a_file'
    blocker.write_text('not a directory')
    with pytest.raises(WriterError) as info:
        BagWriter(blocker / 'x.mcap')
    assert str(info.value) == f'cannot create {blocker / "x.mcap"}: Not a directory'
    with pytest.raises(WriterError, match='cannot create .*: Not a directory'):
        BagDirectoryWriter(blocker / 'bag')
    assert sorted(p.name for p in tmp_path.iterdir()) == ['a_file']


def test_unwritable_directory(tmp_path: Path) -> None:
    """A directory without write permission (as an unprivileged user: root may write anyway)."""
    base = Path(tempfile.mkdtemp(prefix='rover_ro_'))  # under /tmp: reachable by 'nobody'
    try:
        base.chmod(0o755)
        ro = base / 'ro'
        ro.mkdir(mode=0o555)
        ro.chmod(0o555)
        code = textwrap.dedent(f'''
            import os
            from rover_bag.writer import BagWriter, WriterError
            if os.geteuid() == 0:  # imports first: the interpreter may live where nobody reads
                os.setgid(65534)
                os.setuid(65534)
            try:
                BagWriter({str(ro / "x.mcap")!r})
            except WriterError as exc:
                print(exc)
            ''')
        proc = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                              timeout=60, env={**os.environ, 'PYTHONDONTWRITEBYTECODE': '1'})
        assert proc.stdout.strip() == f'cannot create {ro / "x.mcap"}: Permission denied', (
            proc.stdout + proc.stderr)
        assert list(ro.iterdir()) == []
    finally:
        (base / 'ro').chmod(0o755)
        for p in sorted(base.rglob('*'), reverse=True):
            p.rmdir() if p.is_dir() else p.unlink()
        base.rmdir()


def test_real_file_size_limit(tmp_path: Path) -> None:
    """RLIMIT_FSIZE: the kernel refuses to grow the file (EFBIG), partway through a write."""
    path = tmp_path / 'limited.mcap'
    code = textwrap.dedent(f'''
        import json, resource, signal, struct, sys
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (30_000, 30_000))
        from rover_bag.writer import BagWriter, TopicInfo, WriterOptions
        w = BagWriter({str(path)!r}, options=WriterOptions(chunk_size=1024, compression='none',
                                                           flush_interval_s=None))
        w.add_topic(TopicInfo(name='/a', type='std_msgs/msg/UInt32'))
        for i in range(3000):
            w.write('/a', b'\\x00\\x01\\x00\\x00' + struct.pack('<I', i), log_time_ns=1000 + i)
        w.close()
        print(json.dumps({{'error': w.write_error, 'lost': w.lost_messages, 'kept': w.counts()}}))
        ''')
    proc = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out['error'] == f'cannot write to {path}: {os.strerror(errno.EFBIG)}'
    assert path.stat().st_size <= 30_000
    counts, values, _ = _recovered(path)
    assert counts == out['kept'] and out['kept']['/a'] + out['lost'] == 3000
    assert values == list(range(out['kept']['/a']))


# -- the recorder -----------------------------------------------------------------------------
@pytest.fixture
def env() -> Iterator[RosTestEnv]:
    with ros_test_env() as e:
        yield e


def test_recorder_on_a_full_disk(env: RosTestEnv, tmp_path: Path, full_disk: type[_FullDisk],
                                 capfd: pytest.CaptureFixture[str]) -> None:
    full_disk.room = 8_000
    topic = f'/w{uuid.uuid4().hex[:8]}'
    n = 400
    qos = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE)
    pub = env.node('write_error_pub').create_publisher(UInt32, topic, qos)
    path = tmp_path / 'rec.mcap'
    rec = Recorder.create(path, {topic: UInt32}, context=env.context,
                          options=RecorderOptions(qos_depth=n, writer=SMALL_CHUNKS))
    env.executor.add_node(rec.node)
    try:
        assert env.spin_until(lambda: pub.get_subscription_count() > 0, 10.0)
        for i in range(n):
            pub.publish(UInt32(data=i))
        assert env.spin_until(
            lambda: sum(rec.counts().values()) + rec.lost_to_write_errors == n, 20.0), (
            rec.counts(), rec.lost_to_write_errors)
    finally:
        rec.close()
    assert rec.write_error == f'cannot write to {path}: {ENOSPC_TEXT}'
    assert rec.lost_to_write_errors > 0 and rec.lost_counts() == {topic: rec.lost_to_write_errors}
    counts, values, _ = _recovered(path)
    assert counts == rec.counts() == {topic: n - rec.lost_to_write_errors}
    assert values == list(range(counts[topic]))
    err = capfd.readouterr().err
    # logged twice in all (when it happened; on close with the count), not once per message
    assert err.count(ENOSPC_TEXT) == 2, err
    assert f'{rec.lost_to_write_errors} messages lost, {counts[topic]} in the file' in err


def test_recorder_that_cannot_start_raises_one_line_and_leaves_nothing(
        env: RosTestEnv, tmp_path: Path, full_disk: type[_FullDisk]) -> None:
    blocker = tmp_path / 'a_file'
    blocker.write_text('not a directory')
    with pytest.raises(RecorderError) as info:
        Recorder.create(blocker / 'bag', ['/x:std_msgs/msg/UInt32'], context=env.context)
    assert str(info.value) == f'cannot create {blocker / "bag"}: Not a directory'
    with pytest.raises(RecorderError) as info:  # the disk is full from the start
        Recorder.create(tmp_path / 'run.mcap', ['/x:std_msgs/msg/UInt32'], context=env.context)
    assert str(info.value) == f'cannot create {tmp_path / "run.mcap"}: {ENOSPC_TEXT}'
    assert sorted(p.name for p in tmp_path.iterdir()) == ['a_file']
