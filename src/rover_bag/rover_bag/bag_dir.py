"""rosbag2 bag directories (pure: no rclpy): ``DIR/DIR_0.mcap`` plus ``DIR/metadata.yaml``.

:class:`BagDirectoryWriter` writes the same MCAP file as :class:`~.writer.BagWriter`, in a
directory with its rosbag2 ``metadata.yaml``; :func:`open_writer` picks one of the two by the
target's name (``x.mcap``: a file, anything else: a directory, as ``ros2 bag record -o``).
"""
from __future__ import annotations

import contextlib
import errno
import os
from pathlib import Path
from typing import Mapping

from . import strict_yaml
from .reader import BAG_METADATA_FILE
from .writer import (BagWriter, WriterError, WriterOptions, _missing_parents, _os_error_text,
                     _remove_dirs)



def is_bag_directory_target(path: str | os.PathLike[str]) -> bool:
    """Return True for a bag directory target: no ``.mcap`` suffix (``ros2 bag -o``)."""
    return Path(path).suffix.lower() != '.mcap'


def bag_directory_file(directory: str | os.PathLike[str]) -> Path:
    """``DIR/DIR_0.mcap``: the one storage file ``ros2 bag record -s mcap -o DIR`` writes."""
    d = Path(directory)
    return d / f'{d.name}_0.mcap'


class BagDirectoryWriter(BagWriter):
    """A rosbag2 bag directory: ``DIR/DIR_0.mcap`` plus ``DIR/metadata.yaml`` on close.

    The MCAP file is the same as :class:`BagWriter` writes; ``metadata.yaml`` holds the same
    bag info (``rosbag2_bagfile_information``, version 9) as the file's ``rosbag2`` record,
    written on close, as rosbag2 does. ``ros2 bag`` refuses an existing output directory;
    here an existing one is refused unless ``overwrite`` (then only the two files are
    replaced; a stale ``metadata.yaml`` is removed first so a killed run never pairs a new
    MCAP file with old metadata).
    """

    def __init__(self, directory: str | os.PathLike[str], *,
                 options: WriterOptions = WriterOptions(),
                 custom_data: Mapping[str, str] | None = None) -> None:
        self.directory = Path(directory)
        if self.directory.exists() and not self.directory.is_dir():
            raise WriterError(f'{self.directory} exists and is not a directory')
        try:
            busy = self.directory.is_dir() and any(self.directory.iterdir())
        except OSError as exc:
            raise WriterError(f'cannot create {self.directory}: {_os_error_text(exc)}') from exc
        if busy and not options.overwrite:
            raise WriterError(f'output directory {self.directory} already exists and is not '
                              f'empty (pass overwrite=True to replace the bag in it)')
        made = _missing_parents(self.directory / BAG_METADATA_FILE)
        self._made_bag_dirs = made
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            (self.directory / BAG_METADATA_FILE).unlink(missing_ok=True)
        except FileExistsError as exc:  # an ancestor is a file
            raise WriterError(
                f'cannot create {self.directory}: {os.strerror(errno.ENOTDIR)}') from exc
        except OSError as exc:
            _remove_dirs(made)
            raise WriterError(f'cannot create {self.directory}: {_os_error_text(exc)}') from exc
        try:
            super().__init__(bag_directory_file(self.directory), options=options,
                             custom_data=custom_data)
        except WriterError:
            _remove_dirs(made)  # no empty bag directory is left behind either
            raise

    def close(self) -> None:
        """Finalise the MCAP file, then write ``metadata.yaml`` beside it; idempotent.

        After a write error there is no ``metadata.yaml`` (the directory then holds one
        unfinalised ``.mcap`` file, read with ``recover=True``); an error writing
        ``metadata.yaml`` itself is kept in :attr:`write_error` (the MCAP file is complete).
        """
        was_closed = self.closed
        super().close()
        if was_closed or self.write_error is not None:
            return
        meta = self.bag_metadata()
        text = strict_yaml.dump({'rosbag2_bagfile_information': meta}, sort_keys=False,
                              default_flow_style=False)
        target = self.directory / BAG_METADATA_FILE
        tmp = target.with_suffix('.yaml.tmp')
        try:
            tmp.write_text(text, encoding='utf-8')
            os.replace(tmp, target)
        except OSError as exc:
            self._error = f'cannot write {target}: {_os_error_text(exc)}'
            with contextlib.suppress(OSError):
                tmp.unlink(missing_ok=True)

    def discard(self) -> None:
        """As :meth:`BagWriter.discard`, and the bag directory too if this writer made it."""
        super().discard()
        _remove_dirs(self._made_bag_dirs)


def open_writer(path: str | os.PathLike[str], *, options: WriterOptions = WriterOptions(),
                custom_data: Mapping[str, str] | None = None) -> BagWriter:
    """Open a :class:`BagWriter` for ``x.mcap``, else a :class:`BagDirectoryWriter`."""
    if is_bag_directory_target(path):
        return BagDirectoryWriter(path, options=options, custom_data=custom_data)
    return BagWriter(path, options=options, custom_data=custom_data)
