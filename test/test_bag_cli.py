"""The ``bag`` command line: its help names every subcommand, and failures are one line."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=60)


def test_bag_help_names_every_subcommand() -> None:
    out = _run('-m', 'rover_bag', '--help')
    assert out.returncode == 0
    for command in ('bag info BAG', 'bag play BAG', 'bag record -o OUT', '--verify',
                    '--recover'):
        assert command in out.stdout, out.stdout
    assert 'bag directory (with metadata.yaml) or .mcap file' in out.stdout


@pytest.mark.parametrize('command', [('-m', 'rover_bag', 'play'), ('-m', 'rover_bringup.player')])
def test_play_help_takes_a_bag_directory_or_a_file(command: tuple[str, ...]) -> None:
    out = _run(*command, '--help')
    assert out.returncode == 0
    assert 'bag directory (with metadata.yaml) or .mcap file' in out.stdout
    assert '--clock-topic NAME' in out.stdout


def test_record_that_cannot_create_its_bag_exits_2_in_one_line(tmp_path: Path) -> None:
    blocker = tmp_path / 'a_file'
    blocker.write_text('')
    for prog, command in (('bag record', ('-m', 'rover_bag', 'record')),
                          ('record', ('-m', 'rover_bringup.recorder_node'))):
        out = _run(*command, '-o', str(blocker / 'run.mcap'), '--topics', '/x')
        assert out.returncode == 2, out.stderr
        assert out.stderr.strip().splitlines() == [
            f'{prog}: error: cannot create {blocker / "run.mcap"}: Not a directory']
    assert sorted(p.name for p in tmp_path.iterdir()) == ['a_file']
