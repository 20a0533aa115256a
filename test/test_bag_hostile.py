"""Hostile bags: every cost is bounded by the file and by named limits, every error is one line.

The files are crafted here, small: a zstd or lz4 chunk of zeros that expands to far more than
it declares, a chunk declaring 4 GiB, a CRC-0 chunk of garbage, a record whose length runs
past its section, a ``metadata.yaml`` naming files outside its bag directory. Memory is
measured with tracemalloc (peaks of a few MiB where an unbounded reader allocates the
declared or expanded size); work is shown by the error, which names the first byte read.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tracemalloc
from pathlib import Path
from typing import Callable

import lz4.frame
import pytest
import zstandard
from support.hostile import MIB, bag_dir, chunk, crafted_bag, laughs, message_record, set_files

from rover_bag import reader as reader_mod
from rover_bag import recover
from rover_bag.reader import BagError, BagReader
from rover_bag.recover import MAX_CHUNK_BYTES, McapFormatError

ZEROS = bytes(64 * MIB)  # 64 MiB of zeros: 2 KiB as zstd


def _peak_mib(action: Callable[[], object]) -> float:
    tracemalloc.start()
    try:
        action()
    finally:
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    return peak / MIB


def _read_all(path: Path, **kwargs: object) -> None:
    with BagReader(path, **kwargs) as r:  # type: ignore[arg-type]
        list(r.messages())


@pytest.fixture(scope='module')
def zstd_zeros() -> bytes:
    data = zstandard.compress(ZEROS)
    assert len(data) < 8 * 1024  # the bomb is small on disk
    return data


def test_zstd_bomb_over_the_cap_is_refused_before_decompressing(tmp_path: Path,
                                                                zstd_zeros: bytes) -> None:
    bag = crafted_bag(tmp_path / 'bomb.mcap', chunk(zstd_zeros, compression='zstd',
                                                      declared=64 * MIB))
    errors: list[str] = []

    def read() -> None:
        with pytest.raises(BagError) as err:
            _read_all(bag, max_chunk_bytes=1 * MIB)  # a low cap: 64 MiB declared is over it
        errors.append(str(err.value))

    assert _peak_mib(read) < 2.0
    assert 'declares 67108864 bytes uncompressed, over the limit of 1048576 bytes' in errors[0]
    assert '\n' not in errors[0] and len(errors[0]) <= 300


def test_zstd_bomb_that_lies_about_its_size_stops_at_the_declared_size(tmp_path: Path,
                                                                       zstd_zeros: bytes) -> None:
    # declares 1000 bytes, expands to 64 MiB: decompression stops at 1000 (+ 1 byte to tell)
    bag = crafted_bag(tmp_path / 'liar.mcap', chunk(zstd_zeros, compression='zstd',
                                                      declared=1000))
    errors: list[str] = []

    def read() -> None:
        with pytest.raises(BagError) as err:
            _read_all(bag)
        errors.append(str(err.value))

    assert _peak_mib(read) < 2.0
    # the zeros parse as a record of opcode 0 at byte 0, which stops it even earlier
    assert 'opcode 0x00 at byte 0' in errors[0]


def test_valid_records_then_expansion_past_the_declared_size(tmp_path: Path) -> None:
    body = message_record(1)
    data = zstandard.compress(body + ZEROS[:8 * MIB])
    bag = crafted_bag(tmp_path / 'tail.mcap',
                       chunk(data, compression='zstd', declared=len(body)))
    errors: list[str] = []

    def read() -> None:
        with pytest.raises(BagError) as err:
            _read_all(bag)
        errors.append(str(err.value))

    assert _peak_mib(read) < 2.0
    assert f'expands past the {len(body)} uncompressed bytes it declares' in errors[0]


def test_lz4_bomb_is_bounded_too(tmp_path: Path) -> None:
    data = lz4.frame.compress(ZEROS)
    bag = crafted_bag(tmp_path / 'lz4.mcap', chunk(data, compression='lz4', declared=1000))
    errors: list[str] = []

    def read() -> None:
        with pytest.raises(BagError) as err:
            _read_all(bag)
        errors.append(str(err.value))

    assert _peak_mib(read) < 2.0 + len(data) / MIB  # the compressed chunk itself is read
    assert 'opcode 0x00 at byte 0' in errors[0]


def test_crc0_chunk_claiming_4_gib_is_refused_at_once(tmp_path: Path, zstd_zeros: bytes) -> None:
    # CRC 0: no checksum to stop a scan of garbage; the claimed size alone must not cost work
    bag = crafted_bag(tmp_path / 'claim.mcap', chunk(zstd_zeros, compression='zstd',
                                                       declared=4 * 1024 * MIB))
    with pytest.raises(BagError, match=f'over the limit of {MAX_CHUNK_BYTES} bytes'):
        _read_all(bag)
    # and the recovery scan skips it with the same reason, reading nothing else
    with BagReader(bag, recover=True) as r:
        assert r.info.message_count == 0
        assert f'over the limit of {MAX_CHUNK_BYTES} bytes' in r.info.stop_reason


def test_crc0_garbage_chunk_under_the_cap_costs_one_step_not_its_claim(
        tmp_path: Path, zstd_zeros: bytes) -> None:
    # 64 MiB declared (under the cap) of zeros, CRC 0: every 9 bytes parse as an empty record
    # of opcode 0, which a permissive reader walks through 7.5 million times. Refused at its
    # first record, after decompressing one step (DECOMPRESS_STEP_BYTES), not 64 MiB.
    bag = crafted_bag(tmp_path / 'crc0.mcap', chunk(zstd_zeros, compression='zstd',
                                                      declared=64 * MIB))
    errors: list[str] = []

    def read() -> None:
        with pytest.raises(BagError) as err:
            _read_all(bag)
        errors.append(str(err.value))

    assert _peak_mib(read) < 2.5 * recover.DECOMPRESS_STEP_BYTES / MIB
    assert 'record with opcode 0x00 at byte 0 of its data' in errors[0]


def test_chunk_records_must_fit_their_chunk() -> None:
    body = message_record(3)
    # the message claims 1000 bytes more than the chunk holds
    bad = body[:1] + (len(body) - 9 + 1000).to_bytes(8, 'little') + body[9:]
    with pytest.raises(McapFormatError, match='runs past'):
        recover.chunk_records(chunk(bad, compression='', declared=len(bad)))
    # a chunk whose data is shorter than it declares
    with pytest.raises(McapFormatError, match='ends after'):
        recover.chunk_records(chunk(body, compression='', declared=len(body) + 20))
    # CRC checked when it is not 0
    with pytest.raises(McapFormatError, match='CRC mismatch'):
        recover.chunk_records(chunk(body, compression='', declared=len(body), crc=12345))
    assert len(recover.chunk_records(chunk(body, compression='', declared=len(body)))) == 1


def test_verify_checks_record_lengths(tmp_path: Path) -> None:
    good = message_record(1)
    ch = chunk(good, compression='', declared=len(good))
    ok = crafted_bag(tmp_path / 'ok.mcap', ch)
    with BagReader(ok) as r:
        assert r.verify() == 1
    # a top-level record whose length runs into the summary: the chunk indexes never see it,
    # and a reader going by them alone reads the file as fine
    overlong = bytes([0x0C]) + (10_000).to_bytes(8, 'little') + b'\x00' * 16
    bad = crafted_bag(tmp_path / 'bad.mcap', ch, extra_record=overlong)
    with BagReader(bad) as r:
        assert len(list(r.messages())) == 1
        with pytest.raises(BagError, match='runs past the data section'):
            r.verify()
    proc = subprocess.run([sys.executable, '-m', 'rover_bag', str(bad), '--verify'],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and 'runs past the data section' in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and 'Traceback' not in proc.stderr
    # the summary's message count must match what the data holds
    wrong = crafted_bag(tmp_path / 'count.mcap', ch, message_count=5)
    with BagReader(wrong) as r, pytest.raises(BagError, match='summary says 5 messages, read 1'):
        r.verify()


def test_cli_on_a_bomb_is_one_line(tmp_path: Path, zstd_zeros: bytes) -> None:
    bag = crafted_bag(tmp_path / 'bomb.mcap', chunk(zstd_zeros, compression='zstd',
                                                      declared=4 * 1024 * MIB))
    for args in ([str(bag), '--verify'], [str(bag), '--recover', '--verify']):
        proc = subprocess.run([sys.executable, '-m', 'rover_bag', *args], capture_output=True,
                              text=True, timeout=60)
        assert 'Traceback' not in proc.stderr
        if '--recover' in args:  # the damaged chunk is skipped, and said so
            assert proc.returncode == 0 and 'over the limit' in proc.stdout
        else:
            assert proc.returncode == 1 and len(proc.stderr.strip().splitlines()) == 1
            assert 'over the limit' in proc.stderr


# -- metadata.yaml ----------------------------------------------------------------------------
@pytest.mark.parametrize('entry, why', [
    ('/etc/passwd', 'not inside the bag directory'),
    ('../x', 'not inside the bag directory'),
    ('sub/../../x', 'not inside the bag directory'),
    ('link.mcap', 'leads out of the bag directory'),
])
def test_metadata_may_only_name_files_inside_the_bag(tmp_path: Path, entry: str, why: str) -> None:
    bag = bag_dir(tmp_path / 'b')
    outside = tmp_path / 'outside.mcap'
    outside.write_bytes((bag / 'b_0.mcap').read_bytes())
    os.symlink(outside, bag / 'link.mcap')
    set_files(bag, [entry])
    with pytest.raises(BagError, match=why):
        BagReader(bag)
    proc = subprocess.run([sys.executable, '-m', 'rover_bag', 'info', str(bag)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and why in proc.stderr, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_a_symlink_inside_the_bag_is_fine(tmp_path: Path) -> None:
    bag = bag_dir(tmp_path / 'b')
    os.symlink('b_0.mcap', bag / 'alias.mcap')
    set_files(bag, ['alias.mcap'])
    with BagReader(bag) as r:
        assert r.info.message_count == 1


def test_metadata_yaml_billion_laughs_duplicates_and_size(tmp_path: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    bag = bag_dir(tmp_path / 'b')
    meta = bag / 'metadata.yaml'
    meta.write_text('rosbag2_bagfile_information:\n  x: 1\n' + laughs())
    errors: list[str] = []

    def read() -> None:
        with pytest.raises(BagError) as err:
            BagReader(bag)
        errors.append(str(err.value))

    assert _peak_mib(read) < 5.0
    assert f'{meta}:3:5: not valid YAML: anchor &a0 is not allowed' in errors[0]
    meta.write_text('rosbag2_bagfile_information:\n  version: 9\n  version: 8\n')
    with pytest.raises(BagError, match=r"metadata.yaml:3:3: .*duplicate key 'version'"):
        BagReader(bag)
    monkeypatch.setattr(reader_mod, 'MAX_METADATA_BYTES', 100)
    meta.write_text('rosbag2_bagfile_information:\n' + '  # padding\n' * 20)
    with pytest.raises(BagError, match='over the limit of 100 bytes'):
        BagReader(bag)


def test_many_tiny_messages_are_streamed_not_held(tmp_path: Path) -> None:
    # A few KiB of zstd can hold millions of valid 31-byte messages (with a good CRC): a
    # reader that decodes a chunk into a list holds ~10 times its size in objects. Here the
    # reader's peak is compared with that of such a list, for a chunk of 8000 messages.
    import zlib
    n = 8000
    raw = b''.join(message_record(i) for i in range(n))
    ch = chunk(zstandard.compress(raw), compression='zstd', declared=len(raw),
                   crc=zlib.crc32(raw))
    ch.message_end_time = 1000 + n
    bag = crafted_bag(tmp_path / 'many.mcap', ch, message_count=n)
    counted: list[int] = []

    def read(recover: bool) -> None:
        with BagReader(bag, recover=recover) as r:
            counted.append(sum(1 for _ in r.messages()))
            counted.append(r.verify())

    as_list = _peak_mib(lambda: recover.chunk_records(ch))
    for recover_ in (False, True):
        assert _peak_mib(lambda: read(recover_)) < min(1.0, as_list / 4)
    assert counted == [n] * 4
