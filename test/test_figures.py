"""Figures 5-8 from a recorded run; the CLI's error paths; the bag layer's run-context metadata."""
from __future__ import annotations

import os

from support.domains import session_domain

# DDS isolation before any rclpy context exists (Fast DDS accepts domain ids up to 232).
os.environ['ROS_DOMAIN_ID'] = str(session_domain(200, 33))  # per xdist worker
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'

import shutil  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

from rover_bringup import figures  # noqa: E402
from rover_bag import BagReader, BagWriter, TopicInfo, WriterError  # noqa: E402
from rover_bringup.config import default_config_path  # noqa: E402
from rover_bringup.run_context import load_run_context  # noqa: E402

HANG_S = 300  # a hang guard for a figures CLI process on a loaded machine, not a timing claim

PNG_MAGIC = b'\x89PNG\r\n\x1a\n'
SUFFIXES = ('fig5_trajectory', 'fig6_states', 'fig7_disturbance', 'fig8_control')
REPO = Path(__file__).resolve().parent.parent

from support.short_run import SHORT_SCENARIO  # noqa: E402,F401 - run_bag's scenario (conftest)


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join(
        str(p) for p in sorted((REPO / 'src').iterdir()) if p.is_dir()
    )
    return env


def _check_png(path: Path) -> None:
    import matplotlib.image as mpimg
    assert path.exists(), path
    assert path.read_bytes()[:8] == PNG_MAGIC
    assert path.stat().st_size > 20_000, (path, path.stat().st_size)
    img = mpimg.imread(path)
    assert img.shape[0] >= 400 and img.shape[1] >= 600
    assert float(img[..., :3].std()) > 0.02  # not a blank canvas


def test_figures_from_a_recorded_run(run_bag: Path, tmp_path: Path) -> None:
    written, notes = figures.make_figures(run_bag, out_dir=tmp_path / 'out')
    assert notes == []
    assert [p.name for p in written] == [f'run_{s}.png' for s in SUFFIXES]
    for p in written:
        _check_png(p)


def test_run_context_comes_from_the_bag(run_bag: Path, tmp_path: Path) -> None:
    with BagReader(run_bag) as reader:
        meta = reader.metadata('rover_run')
        assert meta is not None and meta['scenario_yaml'] == SHORT_SCENARIO
        ctx = load_run_context(reader)
        assert 'rover_run' in ctx.source
        values = ctx.values()
        assert values['simulator']['rough_regions'][:2] == [2.0, 3.17]
        assert values['range_bearing_sensor']['landmarks'] == [1.6, 1.9, 2.6, 4.6, 3.6, 2.3]
        # an explicit file replaces the recorded text
        paper = default_config_path('scenario_paper.yaml')
        ctx2 = load_run_context(reader, scenario=paper)
        assert ctx2.values()['simulator']['rough_regions'][:2] == [2.15, 3.1917]
        data = figures.RunData.from_bag(reader)
    rt = data.series['/observer/rough_terrain']
    onsets = figures._onset_times(data)
    assert len(onsets) >= 1 and 8.0 < onsets[0] < 16.0, onsets  # detection happened in the run
    assert rt['threshold'][0] == 0.4
    assert len(data.landmarks_est) == 3


def test_cli_prints_paths_and_writes_beside_the_bag(run_bag: Path, tmp_path: Path) -> None:
    bag = tmp_path / 'copy.mcap'
    shutil.copy(run_bag, bag)
    proc = subprocess.run([sys.executable, '-m', 'rover_bringup.figures', str(bag)], env=_env(),
                          capture_output=True, text=True, timeout=HANG_S)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.split()
    assert lines == [str(tmp_path / f'copy_{s}.png') for s in SUFFIXES]
    for line in lines:
        _check_png(Path(line))


def _one_error_line(capsys: pytest.CaptureFixture[str], rc: int) -> str:
    out = capsys.readouterr()
    assert rc == 2
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith('figures: error: '), out.err
    assert 'Traceback' not in out.err and out.out == ''
    return lines[0]


def test_cli_error_paths(
    run_bag: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = ['--out-dir', str(tmp_path / 'none')]
    assert 'cannot open' in _one_error_line(
        capsys, figures.main([str(tmp_path / 'nope.mcap'), *out])
    )
    assert 'directory' in _one_error_line(capsys, figures.main([str(tmp_path), *out]))
    empty = tmp_path / 'empty.mcap'
    empty.write_bytes(b'')
    assert 'empty' in _one_error_line(capsys, figures.main([str(empty), *out]))
    text = tmp_path / 'notes.mcap'
    text.write_text('this is not a bag\n' * 20)
    assert 'not an MCAP file' in _one_error_line(capsys, figures.main([str(text), *out]))
    truncated = tmp_path / 'truncated.mcap'
    data = run_bag.read_bytes()
    truncated.write_bytes(data[:len(data) * 2 // 3])
    assert 'recover' in _one_error_line(capsys, figures.main([str(truncated), *out]))
    # a bag without the graph's topics
    only_clock = tmp_path / 'clock_only.mcap'
    with BagWriter(only_clock) as w:
        w.add_topic(TopicInfo(name='/clock', type='rosgraph_msgs/msg/Clock'))
        w.write('/clock', b'\x00\x01\x00\x00' + bytes(8), log_time_ns=1)
    line = _one_error_line(capsys, figures.main([str(only_clock), *out]))
    assert '/rover/ground_truth' in line and '/control/thrust' in line
    assert 'no figure' in _one_error_line(
        capsys, figures.main([str(only_clock), '--partial', *out])
    )
    # a bad scenario file given explicitly
    bad = tmp_path / 'bad.yaml'
    bad.write_text('scenario: [1, 2\n')
    assert 'bad.yaml' in _one_error_line(
        capsys, figures.main([str(run_bag), '--scenario', str(bad), *out])
    )
    assert not (tmp_path / 'none').exists()


def test_cli_error_in_a_fresh_process_has_no_traceback(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, '-m', 'rover_bringup.figures', str(tmp_path / 'missing.mcap')],
        env=_env(),
        capture_output=True,
        text=True,
        timeout=HANG_S,
    )
    assert proc.returncode == 2
    assert proc.stdout == ''
    assert proc.stderr.strip().count('\n') == 0 and 'Traceback' not in proc.stderr
    assert proc.stderr.startswith('figures: error: cannot open')


def test_recovered_and_partial_bags(run_bag: Path, tmp_path: Path) -> None:
    truncated = tmp_path / 'killed.mcap'
    data = run_bag.read_bytes()
    truncated.write_bytes(data[:len(data) * 2 // 3])
    with BagReader(truncated, recover=True) as reader:
        assert reader.metadata('rover_run') is not None  # written at the start: survives a kill
    written, _ = figures.make_figures(
        truncated, out_dir=tmp_path / 'rec', recover=True, partial=True
    )
    assert written
    for p in written:
        _check_png(p)
    # only the thrust topic -> with --partial just Fig. 8
    thrust_only = tmp_path / 'thrust.mcap'
    with BagReader(run_bag) as r, BagWriter(thrust_only) as w:
        w.add_topic(TopicInfo(name='/control/thrust', type='geometry_msgs/msg/WrenchStamped'))
        for m in r.messages(['/control/thrust']):
            w.write(m.topic, m.data, log_time_ns=m.log_time_ns)
    written, notes = figures.make_figures(thrust_only, out_dir=tmp_path / 'part', partial=True)
    assert [p.name for p in written] == ['thrust_fig8_control.png'] and len(notes) == 3
    _check_png(written[0])


def test_bag_metadata_api(tmp_path: Path) -> None:
    path = tmp_path / 'm.mcap'
    with BagWriter(path) as w:
        w.add_topic(TopicInfo(name='/clock', type='rosgraph_msgs/msg/Clock'))
        w.add_metadata('rover_run', {'params_yaml': 'a: 1\n', 'scenario_yaml': ''})
        w.write('/clock', b'\x00\x01\x00\x00' + bytes(8), log_time_ns=5)
        w.add_metadata('rover_run', {'params_yaml': 'a: 2\n', 'scenario_yaml': ''})
        with pytest.raises(WriterError, match='reserved'):
            w.add_metadata('rosbag2', {'x': 'y'})
        with pytest.raises(WriterError, match='strings'):
            w.add_metadata('other', {'x': 1})  # type: ignore[dict-item]
    with pytest.raises(WriterError, match='closed'):
        w.add_metadata('late', {})
    with BagReader(path) as r:
        assert r.metadata('rover_run') == {'params_yaml': 'a: 2\n', 'scenario_yaml': ''}
        assert r.metadata('absent') is None
        assert [n for n, _ in r.metadata_records()] == ['rover_run', 'rover_run', 'rosbag2']
        assert r.info.rosbag2_metadata is not None and r.info.message_count == 1
    with BagReader(path, recover=True) as r:
        assert r.metadata('rover_run') == {'params_yaml': 'a: 2\n', 'scenario_yaml': ''}


def _two_onset_run() -> figures.RunData:
    """Return a hand-made run whose detection switches on twice, at 15.75 s and 27.50 s."""
    import numpy as np
    t = np.arange(160) * 0.25
    detected = (((t >= 15.75) & (t < 17.0)) | ((t >= 27.5) & (t < 28.5))).astype(float)
    s = figures.Series
    series = {
        figures.TRUTH: s(t, {'x': 0.05 * t, 'y': 0.0 * t, 'psi': 0.0 * t}),
        figures.SLAM_POSE: s(t, {'x': 0.05 * t, 'y': 0.01 + 0.0 * t, 'psi': 0.0 * t}),
        figures.TRUTH_TWIST: s(t, {'v': 0.05 + 0.0 * t, 'omega': 0.0 * t}),
        figures.ROUGH: s(t, {'detected': detected, 'abs_z': detected,
                             'threshold': 0.4 + 0.0 * t}),
        figures.DISTURBANCE: s(t, {'z_t1': 0.6 * detected, 'z_r1': 0.0 * t}),
        figures.THRUST: s(t, {'u_c': 0.1 + 0.0 * t, 'm_c': 0.0 * t}),
    }
    return figures.RunData(series=series, landmarks_est=np.zeros((0, 2)), bag=Path('x.mcap'))


def test_legends_name_every_detection_onset() -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from rover_bringup.config import resolve_all
    data = _two_onset_run()
    assert figures._onset_times(data) == [15.75, 27.5]
    assert figures.onset_label([15.75]) == 'detection onset 15.75 s'
    values = resolve_all(default_config_path('params.yaml'),
                         default_config_path('scenario_paper.yaml'))
    want = 'detection onsets 15.75 s, 27.50 s'
    for key in ('fig5', 'fig6', 'fig7', 'fig8'):
        fig = figures._DRAW[key](data, values, plt)
        try:
            legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
            texts = [[t.get_text() for t in leg.get_texts()] for leg in legends]
            assert legends, key
            for entries in texts:
                assert [e for e in entries if 'onset' in e] == [want], (key, entries)
        finally:
            plt.close(fig)
