"""Small hostile files, crafted at run time (test_bag_hostile, test_strict_yaml, bench/faults.py).

* :func:`crafted_bag` writes an MCAP file around one :func:`chunk` of your making (a zstd
  bomb, a chunk that lies about its size, a CRC-0 chunk of garbage), with a summary that
  indexes it;
* :func:`laughs` is a "billion laughs" YAML document (anchors and aliases);
* :func:`bag_dir` and :func:`set_files` make a rosbag2 bag directory and point its
  ``metadata.yaml`` at other files.

Nothing here is big on disk or in memory: a bomb's size is what it claims or expands to.
"""
from __future__ import annotations

from pathlib import Path

import yaml
from mcap.data_stream import RecordBuilder
from mcap.records import (Channel, Chunk, ChunkIndex, DataEnd, Footer, Header, Message, Schema,
                          Statistics)

from rover_bag.recover import MAGIC
from rover_bag.bag_dir import BagDirectoryWriter
from rover_bag.writer import TopicInfo

MIB = 1024 * 1024


def message_record(i: int) -> bytes:
    """Return one valid MCAP message record (channel 1, an 8-byte CDR body)."""
    rb = RecordBuilder()
    Message(channel_id=1, sequence=i, log_time=1000 + i, publish_time=1000 + i,
            data=b'\x00\x01\x00\x00' + bytes([i % 256]) * 8).write(rb)
    return rb.end()


def chunk(data: bytes, *, compression: str, declared: int, crc: int = 0) -> Chunk:
    """Return a chunk record holding ``data`` that declares ``declared`` uncompressed bytes."""
    return Chunk(compression=compression, data=data, message_start_time=1000,
                 message_end_time=1000, uncompressed_crc=crc, uncompressed_size=declared)


def crafted_bag(path: Path, the_chunk: Chunk, *, extra_record: bytes = b'',
                message_count: int = 1) -> Path:
    """Write an MCAP file with one schema, one channel, ``the_chunk`` and a summary indexing it."""
    rb = RecordBuilder()
    Header(profile='ros2', library='crafted').write(rb)
    head = rb.end()
    schema = Schema(id=1, name='std_msgs/msg/Empty', encoding='ros2msg', data=b'')
    channel = Channel(id=1, schema_id=1, topic='/x', message_encoding='cdr', metadata={})
    Schema.write(schema, rb)
    Channel.write(channel, rb)
    records = rb.end()
    chunk_start = len(MAGIC) + len(head) + len(records)
    the_chunk.write(rb)
    chunk_bytes = rb.end()
    DataEnd(data_section_crc=0).write(rb)
    data_end = rb.end()
    summary_start = chunk_start + len(chunk_bytes) + len(extra_record) + len(data_end)
    schema.write(rb)
    channel.write(rb)
    Statistics(message_count=message_count, schema_count=1, channel_count=1,
               attachment_count=0, metadata_count=0, chunk_count=1,
               message_start_time=the_chunk.message_start_time,
               message_end_time=the_chunk.message_end_time,
               channel_message_counts={1: message_count}).write(rb)
    ChunkIndex(message_start_time=the_chunk.message_start_time,
               message_end_time=the_chunk.message_end_time, chunk_start_offset=chunk_start,
               chunk_length=len(chunk_bytes), message_index_offsets={},
               message_index_length=0, compression=the_chunk.compression,
               compressed_size=len(the_chunk.data),
               uncompressed_size=the_chunk.uncompressed_size).write(rb)
    Footer(summary_start=summary_start, summary_offset_start=0, summary_crc=0).write(rb)
    path.write_bytes(MAGIC + head + records + chunk_bytes + extra_record + data_end + rb.end()
                     + MAGIC)
    return path


def laughs(key: str = 'lol', indent: str = '', levels: int = 9) -> str:
    """Return a "billion laughs" document: ``key`` expands to 10**levels items (aliases)."""
    lines = [f'{indent}a0: &a0 [x, x, x, x, x, x, x, x, x, x]']
    for i in range(1, levels):
        lines.append(f'{indent}a{i}: &a{i} [' + ', '.join([f'*a{i - 1}'] * 10) + ']')
    lines.append(f'{indent}{key}: *a{levels - 1}')
    return '\n'.join(lines) + '\n'


def bag_dir(path: Path) -> Path:
    """Write a rosbag2 bag directory with one message on /e; returns ``path``."""
    with BagDirectoryWriter(path) as w:
        w.add_topic(TopicInfo(name='/e', type='std_msgs/msg/Empty'))
        w.write('/e', b'\x00\x01\x00\x00', log_time_ns=1)
    return path


def set_files(bag: Path, files: list[str]) -> None:
    """Make the bag's ``metadata.yaml`` name ``files`` as its storage files."""
    meta_path = bag / 'metadata.yaml'
    meta = yaml.safe_load(meta_path.read_text())
    meta['rosbag2_bagfile_information']['relative_file_paths'] = files
    meta_path.write_text(yaml.safe_dump(meta))
