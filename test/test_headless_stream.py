"""The headless runner streams (issue 15, deliverable 3): bounded memory, progress lines.

Rows go to the CSV and to the streaming summary as they come (``metrics.RunMetrics``); the
runner holds none unless asked (``keep_rows``). Memory is measured with tracemalloc (allocated
bytes, not timing); progress lines with a zero interval (one per step), not the wall clock.
"""
from __future__ import annotations

import csv
import gc
import io
import random
import statistics
import sys
import tracemalloc

import pytest

from rover_bringup import headless
from rover_bringup.config import default_config_path, resolve_all
from rover_bringup.metrics import StreamingMedian
from rover_bringup.runner import TRAJECTORY_FIELDS, TrajectoryWriter, run, write_trajectory

PARAMS = default_config_path('params.yaml')
SCENARIO = default_config_path('scenario_paper.yaml')


@pytest.fixture(scope='module')
def values():
    """Resolve the paper scenario's values once."""
    return resolve_all(PARAMS, SCENARIO)


@pytest.mark.parametrize('cap', [1, 3, 8, 1 << 16])
def test_streaming_median_is_statistics_median_in_memory_and_spilled(cap: int) -> None:
    rng = random.Random(cap)
    for n in (1, 2, 3, 8, 9, 100, 101):
        # ties, zeros and spread values (speeds are >= 0)
        vals = [rng.choice((0.0, 0.5, 1.0)) if rng.random() < 0.3 else abs(rng.gauss(0.0, 0.1))
                for _ in range(n)]
        m = StreamingMedian(cap)
        for v in vals:
            m.add(v)
        assert m.spilled == (n >= cap)
        assert m.median() == statistics.median(vals)  # the same float, to the last bit
        m.close()
    assert StreamingMedian(cap).median() is None


def test_streamed_rows_are_the_kept_rows_and_the_summary_is_the_same(values) -> None:
    streamed: list[dict[str, float]] = []
    a = run(values, max_steps=60, keep_rows=False, on_row=streamed.append)
    b = run(values, max_steps=60)
    assert a.rows == [] and len(streamed) == 61 and streamed == b.rows
    drop = ('wall_time_s', 'realtime_factor')
    assert ({k: v for k, v in a.summary.items() if k not in drop}
            == {k: v for k, v in b.summary.items() if k not in drop})


def _retained_growth(values, keep_rows: bool, at: tuple[int, int]) -> int:
    """Bytes the run holds at step at[1] more than at step at[0] (tracemalloc, after a gc).

    Tracing starts at step at[0] (it slows every allocation about fivefold): what the run
    allocates from then on and still holds at at[1]. Blocks allocated before and freed in
    between are not subtracted, so this is an upper bound on what it grows by.
    """
    held: dict[int, int] = {}

    def probe(row: dict[str, float]) -> None:
        k = round(row['t_s'] / 0.09)
        if k in at:
            gc.collect()  # also empties the interpreter's free lists, which tracemalloc counts
            if k == at[0]:
                tracemalloc.start()
            held[k] = tracemalloc.get_traced_memory()[0]
    try:
        run(values, max_steps=at[1], keep_rows=keep_rows, on_row=probe)
    finally:
        tracemalloc.stop()
    return held[at[1]] - held[at[0]]


def test_a_streaming_run_does_not_grow_with_its_steps(values) -> None:
    at = (150, 600)  # 13.5 s and 54 s of the paper run: past the detection (15.75 s)
    grown = _retained_growth(values, False, at)
    # what the 450 more rows would cost if they were held: at least their dicts and floats
    row = run(values, max_steps=0).rows[0]
    row_bytes = sys.getsizeof(row) + sum(sys.getsizeof(v) for v in row.values())
    held = (at[1] - at[0]) * row_bytes
    assert row_bytes > 1000 and held > 450_000
    # what may grow: 8 B per open-ground speed (up to MEDIAN_MEMORY_VALUES), the squares
    # visited: bounded, and far below a row per step
    assert grown < 32 * 1024, f'the run holds {grown} B more after {at[1] - at[0]} more steps'
    # and the measure sees held rows: keeping 150 of them grows what the run holds by about that
    assert _retained_growth(values, True, (150, 300)) > 150 * row_bytes / 2


def test_progress_lines_come_every_interval_to_stderr(values) -> None:
    out = io.StringIO()
    run(values, max_steps=4, keep_rows=False, progress=True, progress_every_s=0.0,
        progress_file=out)
    lines = out.getvalue().splitlines()
    assert len(lines) == 5  # interval 0: one line per step
    for k, line in enumerate(lines, start=1):
        assert line.startswith(f'[headless] t={(k - 1) * 0.09:.2f} s of 400.00 s')
        assert f' {k} steps, goal distance ' in line
    quiet = io.StringIO()
    run(values, max_steps=4, progress=False, progress_every_s=0.0, progress_file=quiet)
    assert quiet.getvalue() == ''


def test_cli_streams_the_trajectory_and_prints_progress_unless_told_not_to(tmp_path, capsys):
    out = tmp_path / 'sub' / 'run'
    assert headless.main(['--out', str(out), '--max-steps', '3', '--progress-every', '0']) == 0
    cap = capsys.readouterr()
    assert len([ln for ln in cap.err.splitlines() if ln.startswith('[headless] ')]) == 4
    assert f'trajectory written to {out}.trajectory.csv' in cap.out
    with open(f'{out}.trajectory.csv', newline='') as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 4 and tuple(rows[0]) == TRAJECTORY_FIELDS
    assert not (tmp_path / 'sub' / 'run.trajectory.csv.part').exists()
    assert headless.main(['--out', str(out), '--max-steps', '3', '--progress-every', '0',
                          '--no-progress']) == 0
    assert '[headless]' not in capsys.readouterr().err


def test_a_failed_run_leaves_no_trajectory(tmp_path) -> None:
    path = tmp_path / 't.csv'
    with pytest.raises(RuntimeError):
        with TrajectoryWriter(path) as w:
            w.write(dict.fromkeys(TRAJECTORY_FIELDS, 1.0))
            raise RuntimeError('the run failed')
    assert list(tmp_path.iterdir()) == []
    write_trajectory(path, [dict.fromkeys(TRAJECTORY_FIELDS, 0.5)])
    assert path.read_text().splitlines()[1] == ','.join(['0.5'] * len(TRAJECTORY_FIELDS))


def test_cli_unwritable_trajectory_is_one_line_exit_2(tmp_path, capsys) -> None:
    (tmp_path / 'f').write_text('a file, not a directory')
    assert headless.main(['--trajectory', str(tmp_path / 'f' / 't.csv'), '--max-steps', '1']) == 2
    err = capsys.readouterr().err
    assert err.startswith('headless_run: error: ') and err.count('\n') == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ['f']


def test_cli_exit_code_is_the_run_end_as_the_launchers(tmp_path, capsys):
    # a 1 s duration ends by its duration: exit 1 (rover_common.run_end.EXIT_CODES), never 0
    assert headless.main(['--scenario', '', '--set', 'simulator.duration_s=1.0',
                          '--no-progress']) == 1
    assert 'headless_run: exit 1 (duration)' in capsys.readouterr().err
