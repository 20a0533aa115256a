"""The paper's figures (section IV, Figs. 5-8) from any recorded run.

    python -m rover_bringup.figures BAG [--out-dir DIR] [--params P] [--scenario S]
                                        [--set node.param=value ...] [--recover] [--partial]

Writes, beside the bag unless ``--out-dir`` is given:

* ``<stem>_fig5_trajectory.png`` -- (a) resistance map R_x(x, y)/R_x0 of eq. (44) from the
  scenario's rough regions; (b) the same map with the true and the SLAM trajectories, the
  true landmarks and their SLAM estimates (last ``/slam/landmarks``), start, goal, the
  positions where rough terrain was detected and the detection onset(s);
* ``<stem>_fig6_states.png`` -- x, y, psi (true vs. SLAM estimate) and forward speed v;
* ``<stem>_fig7_disturbance.png`` -- z_t1_hat with the threshold and the detection instant;
* ``<stem>_fig8_control.png`` -- track thrusts F1, F2 and (U_c, M_c).

Run context: the parameter and scenario text come from the bag's ``rover_run`` metadata
record (written by the launcher's recorder) when present; ``--params`` / ``--scenario``
given explicitly replace the recorded ones; what is neither recorded nor given comes from
the package config (``params.yaml``, ``scenario_paper.yaml``).

Bad input (missing, empty, non-MCAP, truncated or corrupt file; a bag without the topics a
figure needs) ends with one ``figures: error: ...`` line on stderr and exit code 2.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from rover_bag import BagError, BagReader, decode
from rover_bringup.run_context import load_run_context
from rover_common import graph

__all__ = ['FIGURES', 'FigureError', 'RunData', 'main', 'make_figures', 'onset_label']

PROG = 'figures'

# The topics the figures read (default-namespace names, from the graph table).
TRUTH, TRUTH_TWIST, ODOMETRY, SLAM_POSE, SLAM_LANDMARKS, DISTURBANCE, ROUGH, THRUST = (
    graph.default_name(k) for k in ('ground_truth', 'ground_truth_twist', 'odometry',
                                    'slam_pose', 'slam_landmarks', 'disturbance',
                                    'rough_terrain', 'thrust'))
TOPIC_TYPES = {name: graph.topic_by_name(name).type for name in (
    TRUTH, TRUTH_TWIST, ODOMETRY, SLAM_POSE, SLAM_LANDMARKS, DISTURBANCE, ROUGH, THRUST)}

# figure key -> (file suffix, topics it cannot do without)
FIGURES: dict[str, tuple[str, tuple[str, ...]]] = {
    'fig5': ('fig5_trajectory', (TRUTH, SLAM_POSE)),
    'fig6': ('fig6_states', (TRUTH, TRUTH_TWIST, SLAM_POSE)),
    'fig7': ('fig7_disturbance', (DISTURBANCE,)),
    'fig8': ('fig8_control', (THRUST,)),
}


class FigureError(ValueError):
    """The figures cannot be made from this input (one-line message)."""


# -- data ---------------------------------------------------------------------------------
def _yaw(q: Any) -> float:
    from rover_common.codec import quaternion_to_yaw
    return quaternion_to_yaw(q.x, q.y, q.z, q.w)


def _t(msg: Any) -> float:
    return msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec


@dataclass
class Series:
    t: np.ndarray
    cols: dict[str, np.ndarray]

    def __getitem__(self, key: str) -> np.ndarray:
        return self.cols[key]

    def __len__(self) -> int:
        return len(self.t)


def _series(rows: list[tuple[float, ...]], names: Sequence[str]) -> Series:
    rows.sort(key=lambda r: r[0])
    arr = np.asarray(rows, dtype=float).reshape(len(rows), len(names) + 1)
    return Series(arr[:, 0], {n: arr[:, i + 1] for i, n in enumerate(names)})


def bag_namespace(topics: Any) -> str:
    """Return the namespace of the rover a bag recorded.

    '' for a bag of the default namespace, '/rover1' when its rover topics are all
    under /rover1 (where its /rover/ground_truth or /slam/pose is).
    """
    names = list(topics)
    if any(n in (TRUTH, SLAM_POSE) for n in names):
        return ''
    for n in names:
        for suffix in (TRUTH, SLAM_POSE):
            if n.endswith(suffix) and len(n) > len(suffix):
                return n[:-len(suffix)]
    return ''


@dataclass
class RunData:
    """The recorded series the figures need (stamps = sim time of the header, s)."""

    series: dict[str, Series]
    landmarks_est: np.ndarray           # (n, 2) last /slam/landmarks
    bag: Path

    def has(self, topic: str) -> bool:
        """Return True when the bag had messages on ``topic``."""
        return topic in self.series and len(self.series[topic]) > 0

    @classmethod
    def from_bag(cls, reader: BagReader) -> RunData:
        """Read the series of every figure topic the bag has (checking their types)."""
        info = reader.info
        # a rover recorded in a namespace (launcher --namespace/--rover): its topics are
        # /NS/slam/pose..., read here under their default-namespace names
        prefix = bag_namespace(t.name for t in info.topics)
        present = {t.name[len(prefix):]: t for t in info.topics if t.name.startswith(prefix + '/')}
        wanted = []
        for topic, typ in TOPIC_TYPES.items():
            summary = present.get(topic)
            if summary is None:
                continue
            if summary.type and summary.type.replace('/msg/', '/') != typ.replace('/msg/', '/'):
                raise FigureError(f'{reader.path}: topic {topic} has type {summary.type}, '
                                  f'expected {typ}')
            wanted.append(topic)
        rows: dict[str, list[tuple[float, ...]]] = {t: [] for t in wanted}
        last_landmarks: tuple[float, Any] | None = None
        for m in reader.messages([prefix + t for t in wanted]):
            msg = decode(m)
            t = _t(msg)
            topic = m.topic[len(prefix):]
            if topic == TRUTH:
                p = msg.pose.position
                rows[topic].append((t, p.x, p.y, _yaw(msg.pose.orientation)))
            elif topic in (TRUTH_TWIST, ODOMETRY):
                rows[topic].append((t, msg.twist.linear.x, msg.twist.angular.z))
            elif topic == SLAM_POSE:
                p = msg.pose.pose.position
                rows[topic].append((t, p.x, p.y, _yaw(msg.pose.pose.orientation)))
            elif topic == SLAM_LANDMARKS:
                rows[topic].append((t, float(len(msg.poses))))
                if last_landmarks is None or t >= last_landmarks[0]:
                    last_landmarks = (t, [(p.position.x, p.position.y) for p in msg.poses])
            elif topic == DISTURBANCE:
                rows[topic].append((t, msg.accel.linear.x, msg.accel.angular.z))
            elif topic == ROUGH:
                rows[topic].append((t, msg.vector.x, msg.vector.y, msg.vector.z))
            elif topic == THRUST:
                rows[topic].append((t, msg.wrench.force.x, -msg.wrench.torque.z))
        names = {
            TRUTH: ('x', 'y', 'psi'),
            TRUTH_TWIST: ('v', 'omega'),
            ODOMETRY: ('v', 'omega'),
            SLAM_POSE: ('x', 'y', 'psi'),
            SLAM_LANDMARKS: ('n',),
            DISTURBANCE: ('z_t1', 'z_r1'),
            ROUGH: ('detected', 'abs_z', 'threshold'),
            THRUST: ('u_c', 'm_c'),
        }
        series = {t: _series(r, names[t]) for t, r in rows.items() if r}
        lms = np.asarray(last_landmarks[1] if last_landmarks else [], dtype=float).reshape(-1, 2)
        return cls(series=series, landmarks_est=lms, bag=Path(reader.path))


# -- figures ------------------------------------------------------------------------------
def _onsets(data: RunData) -> list[int]:
    """Return the indices into /observer/rough_terrain where detection switches on."""
    if not data.has(ROUGH):
        return []
    det = data.series[ROUGH]['detected'] > 0.5
    prev = np.concatenate(([False], det[:-1]))
    return [int(i) for i in np.flatnonzero(det & ~prev)]


def _onset_times(data: RunData) -> list[float]:
    return [float(data.series[ROUGH].t[i]) for i in _onsets(data)]


def onset_label(times: Sequence[float]) -> str:
    """Legend text naming every detection onset: 'detection onsets 15.75 s, 16.65 s'."""
    return (f'detection onset{"s" if len(times) > 1 else ""} '
            + ', '.join(f'{t:.2f} s' for t in times))


def _mark_onsets(ax: Any, times: Iterable[float], label: bool = True) -> None:
    """Draw a line at every onset; one legend entry names them all."""
    times = list(times)
    for k, t in enumerate(times):
        ax.axvline(t, color='tab:red', ls=':', lw=1.2,
                   label=onset_label(times) if (label and k == 0) else None)


def _positions_at(truth: Series, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the true positions at the given stamps (exact, else nearest earlier)."""
    idx = np.clip(np.searchsorted(truth.t, times - 1e-6), 0, len(truth) - 1)
    return truth['x'][idx], truth['y'][idx]


def _extent(
    data: RunData, values: Mapping[str, Mapping[str, Any]]
) -> tuple[float, float, float, float]:
    xs: list[float] = []
    ys: list[float] = []
    truth = data.series[TRUTH]
    xs += [float(truth['x'].min()), float(truth['x'].max())]
    ys += [float(truth['y'].min()), float(truth['y'].max())]
    sim = values['simulator']
    xs.append(sim['start_pose'][0])
    ys.append(sim['start_pose'][1])
    goal = values['potential_guidance']['goal']
    xs.append(goal[0])
    ys.append(goal[1])
    lm = values['range_bearing_sensor']['landmarks']
    xs += lm[0::2]
    ys += lm[1::2]
    flat = sim['rough_regions']
    for i in range(0, len(flat), 5):
        x, y, r = flat[i:i + 3]
        xs += [x - r, x + r]
        ys += [y - r, y + r]
    m = 0.4
    return min(xs) - m, max(xs) + m, min(ys) - m, max(ys) + m


def _resistance_grid(
    values: Mapping[str, Mapping[str, Any]],
    extent: tuple[float, float, float, float],
    n: int = 260,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    from rover_sim.settings import build_sim
    core = build_sim(values['simulator'])
    fld = core.dynamics.field
    x0, x1, y0, y1 = extent
    gx = np.linspace(x0, x1, n)
    gy = np.linspace(y0, y1, max(40, int(n * (y1 - y0) / max(x1 - x0, 1e-9))))
    factor = np.array([[fld.factor(float(x), float(y)) for x in gx] for y in gy])
    return gx, gy, factor, fld.nominal_resistance_n


def _fig5(data: RunData, values: Mapping[str, Mapping[str, Any]], plt: Any) -> Any:
    extent = _extent(data, values)
    gx, gy, factor, r0 = _resistance_grid(values, extent)
    truth = data.series[TRUTH]
    est = data.series[SLAM_POSE]
    sim = values['simulator']
    goal = values['potential_guidance']['goal']
    lm = np.asarray(values['range_bearing_sensor']['landmarks'], dtype=float).reshape(-1, 2)
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(16, 5.6), constrained_layout=True)
    im = ax_a.imshow(factor, origin='lower', extent=(gx[0], gx[-1], gy[0], gy[-1]), aspect='equal',
                     cmap='viridis')
    fig.colorbar(im, ax=ax_a, shrink=0.85, label=r'$R_x / R_{x0}$')
    ax_a.set_title(f'(a) running resistance, eq. (44) ($R_{{x0}}$ = {r0:.4f} N)')
    ax_b.imshow(factor, origin='lower', extent=(gx[0], gx[-1], gy[0], gy[-1]), aspect='equal',
                cmap='Greys', alpha=0.45)
    flat = sim['rough_regions']
    for i in range(0, len(flat), 5):
        x, y, r = flat[i:i + 3]
        ax_b.add_patch(plt.Circle((x, y), r, fill=False, ls='--', color='tab:brown',
                                  label='rough region' if i == 0 else None))
    ax_b.plot(truth['x'], truth['y'], '-', color='tab:blue', lw=1.8, label='true trajectory')
    ax_b.plot(est['x'], est['y'], '--', color='tab:orange', lw=1.4, label='SLAM estimate')
    ax_b.plot(lm[:, 0], lm[:, 1], '^', color='k', ms=8, label='landmarks (true)')
    if len(data.landmarks_est):
        ax_b.plot(data.landmarks_est[:, 0], data.landmarks_est[:, 1], 'x', color='tab:red', ms=9,
                  mew=2, label='landmarks (SLAM, last map)')
    ax_b.plot(
        sim['start_pose'][0], sim['start_pose'][1], 'o', color='tab:green', ms=10, label='start'
    )
    ax_b.plot(goal[0], goal[1], '*', color='gold', mec='k', ms=16, label='goal')
    if data.has(ROUGH):
        rt = data.series[ROUGH]
        on = rt['detected'] > 0.5
        if on.any():
            px, py = _positions_at(truth, rt.t[on])
            ax_b.plot(px, py, '.', color='tab:red', ms=5, label='rough terrain detected')
            idx = _onsets(data)
            for k, i in enumerate(idx):
                ox, oy = _positions_at(truth, rt.t[i:i + 1])
                ax_b.plot(ox, oy, 'D', color='tab:red', mec='k', ms=10,
                          label=onset_label([float(rt.t[j]) for j in idx]) if k == 0 else None)
    for ax in (ax_a, ax_b):
        ax.set_xlabel('x [m]')
        ax.set_ylabel('y [m]')
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
        ax.set_aspect('equal')
    ax_b.set_title('(b) avoidance of the rough terrain region')
    ax_b.legend(loc='upper left', bbox_to_anchor=(1.02, 1.0), fontsize=8, framealpha=0.85)
    fig.suptitle('Fig. 5  Rough terrain and trajectory')
    return fig


def _fig6(data: RunData, values: Mapping[str, Mapping[str, Any]], plt: Any) -> Any:
    truth = data.series[TRUTH]
    est = data.series[SLAM_POSE]
    tw = data.series[TRUTH_TWIST]
    onsets = _onset_times(data)
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True, constrained_layout=True)
    labels = (('x', 'x [m]', '(a)'), ('y', 'y [m]', '(b)'), ('psi', r'$\psi$ [rad]', '(c)'))
    for ax, (key, ylabel, tag) in zip(axes, labels):
        ax.plot(truth.t, truth[key], '-', color='tab:blue', label='true')
        ax.plot(est.t, est[key], '--', color='tab:orange', label='SLAM estimate')
        ax.set_ylabel(ylabel)
        ax.set_title(f'{tag} {key}', loc='left', fontsize=9)
    ax = axes[3]
    if data.has(ODOMETRY):
        od = data.series[ODOMETRY]
        ax.plot(
            od.t, od['v'], '-', color='tab:gray', lw=0.6, alpha=0.6, label='odometry V (measured)'
        )
    ax.plot(tw.t, tw['v'], '-', color='tab:blue', label='true forward speed v')
    ax.set_ylabel('v [m/s]')
    ax.set_title('(d) forward speed', loc='left', fontsize=9)
    ax.set_xlabel('time [s]')
    for a in axes:
        _mark_onsets(a, onsets)
        a.grid(alpha=0.3)
        a.legend(loc='best', fontsize=8)
    fig.suptitle('Fig. 6  State variables')
    return fig


def _fig7(data: RunData, values: Mapping[str, Mapping[str, Any]], plt: Any) -> Any:
    z = data.series[DISTURBANCE]
    if data.has(ROUGH):
        threshold = float(data.series[ROUGH]['threshold'][-1])
    else:
        threshold = float(values['dac_observer']['threshold_on_mps2'])
    fig, ax = plt.subplots(figsize=(9, 4.8), constrained_layout=True)
    ax.plot(z.t, z['z_t1'], '-', color='tab:blue', label=r'$\hat z_{t1}$')
    ax.plot(
        z.t, np.abs(z['z_t1']), '-', color='tab:gray', lw=0.7, alpha=0.8, label=r'$|\hat z_{t1}|$'
    )
    ax.axhline(threshold, color='tab:red', ls='--', lw=1.0,
               label=fr'threshold $\pm\bar z_{{t1}}$ = {threshold:g} m/s$^2$')
    ax.axhline(-threshold, color='tab:red', ls='--', lw=1.0)
    if data.has(ROUGH):
        rt = data.series[ROUGH]
        on = rt['detected'] > 0.5
        if on.any():
            ax.fill_between(rt.t, 0, 1, where=on, transform=ax.get_xaxis_transform(),
                            color='tab:red', alpha=0.12, step='mid', label='detected')
    _mark_onsets(ax, _onset_times(data))
    ax.set_xlabel('time [s]')
    ax.set_ylabel(r'$\hat z_{t1}$ [m/s$^2$]')
    ax.grid(alpha=0.3)
    ax.legend(loc='best', fontsize=8)
    ax.set_title('Fig. 7  Rough terrain parameter (DAC observer estimate)')
    return fig


def _fig8(data: RunData, values: Mapping[str, Mapping[str, Any]], plt: Any) -> Any:
    from rover_sim.dynamics import thrusts_from_force_moment
    th = data.series[THRUST]
    b = float(values['simulator']['half_gauge_b_m'])
    f = np.array([thrusts_from_force_moment(u_c_n=float(u), m_c_nm=float(m), half_gauge_b_m=b)
                  for u, m in zip(th['u_c'], th['m_c'])]).reshape(-1, 2)
    onsets = _onset_times(data)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True, constrained_layout=True)
    ax1.plot(th.t, f[:, 0], '-', color='tab:blue', label='$F_1$')
    ax1.plot(th.t, f[:, 1], '-', color='tab:orange', label='$F_2$')
    ax1.set_ylabel('track thrust [N]')
    ax1.set_title('(a) track thrusts', loc='left', fontsize=9)
    ax2.plot(th.t, th['u_c'], '-', color='tab:green', label='$U_c = F_1 + F_2$ [N]')
    ax2.set_ylabel('$U_c$ [N]')
    ax2r = ax2.twinx()
    ax2r.plot(
        th.t,
        th['m_c'],
        '-',
        color='tab:purple',
        lw=1.0,
        label=f'$M_c = b(F_1 - F_2)$ [N m], b = {b:g} m',
    )
    ax2r.set_ylabel('$M_c$ [N m]')
    ax2.set_title('(b) force and moment', loc='left', fontsize=9)
    ax2.set_xlabel('time [s]')
    for a in (ax1, ax2):
        _mark_onsets(a, onsets)
        a.grid(alpha=0.3)
    ax1.legend(loc='best', fontsize=8)
    h1, l1 = ax2.get_legend_handles_labels()
    h2, l2 = ax2r.get_legend_handles_labels()
    ax2.legend(h1 + h2, l1 + l2, loc='best', fontsize=8)
    fig.suptitle('Fig. 8  Control inputs')
    return fig


_DRAW = {'fig5': _fig5, 'fig6': _fig6, 'fig7': _fig7, 'fig8': _fig8}


def make_figures(
    bag: str | Path,
    *,
    out_dir: str | Path | None = None,
    params: str | Path | None = None,
    scenario: str | Path | None = None,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    recover: bool = False,
    partial: bool = False,
    dpi: int = 120,
) -> tuple[list[Path], list[str]]:
    """Draw Figs. 5-8 from ``bag``; returns (paths written, notes on figures skipped).

    Raises :class:`FigureError` / :class:`BagError` / ``ValueError`` on bad input. With
    ``partial``, a figure whose topics are missing is skipped (noted) instead of an error.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    bag = Path(bag)
    with BagReader(bag, recover=recover) as reader:
        ctx = load_run_context(reader, params=params, scenario=scenario, overrides=overrides)
        data = RunData.from_bag(reader)
    values = ctx.values()
    todo, notes = [], []
    for key, (_, needed) in FIGURES.items():
        missing = [t for t in needed if not data.has(t)]
        if missing:
            notes.append(f'{key}: the bag has no messages on {", ".join(missing)}')
        else:
            todo.append(key)
    if notes and not partial:
        raise FigureError(f'{bag} lacks topics the figures need ({"; ".join(notes)}); '
                          f'--partial draws the others')
    if not todo:
        raise FigureError(f'{bag}: no figure can be drawn ({"; ".join(notes)})')
    out = Path(out_dir) if out_dir is not None else bag.resolve().parent
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise FigureError(f'cannot create {out}: {exc.strerror or exc}') from exc
    written = []
    for key in todo:
        fig = _DRAW[key](data, values, plt)
        path = out / f'{bag.stem}_{FIGURES[key][0]}.png'
        try:
            fig.savefig(path, dpi=dpi)
        except OSError as exc:
            raise FigureError(f'cannot write {path}: {exc.strerror or exc}') from exc
        finally:
            plt.close(fig)
        written.append(path)
    return written, notes


def main(argv: Sequence[str] | None = None) -> int:
    """Draw the figures of a bag (command line); 0, or 2 on bad input."""
    ap = argparse.ArgumentParser(
        prog=PROG, description="The paper's Figs. 5-8 from a recorded run (.mcap)."
    )
    ap.add_argument('bag', help='recorded run (.mcap)')
    ap.add_argument('--out-dir', help='directory for the PNG files (default: beside the bag)')
    ap.add_argument(
        '--params', help="params YAML (default: the bag's recorded one, else the package's)"
    )
    ap.add_argument(
        '--scenario', help="scenario YAML (default: the bag's recorded one, else the paper's)"
    )
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE',
                    help='override a parameter of the run context')
    ap.add_argument('--recover', action='store_true', help='read a bag whose recorder was killed')
    ap.add_argument('--partial', action='store_true', help='draw what the recorded topics allow')
    ap.add_argument('--dpi', type=int, default=120)
    args = ap.parse_args(argv)
    try:
        from rover_bringup.config import parse_overrides
        written, notes = make_figures(args.bag, out_dir=args.out_dir, params=args.params,
                                      scenario=args.scenario, overrides=parse_overrides(args.set),
                                      recover=args.recover, partial=args.partial, dpi=args.dpi)
    except (BagError, FigureError, ValueError, OSError) as exc:
        print(f'{PROG}: error: {_one_line(exc)}', file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - the CLI promises one line, no traceback
        print(f'{PROG}: error: unexpected {type(exc).__name__}: {_one_line(exc)}', file=sys.stderr)
        return 2
    for note in notes:
        print(f'{PROG}: skipped {note}', file=sys.stderr)
    for path in written:
        print(path)
    return 0


def _one_line(exc: BaseException) -> str:
    text = ' '.join(str(exc).split())
    return text or type(exc).__name__


if __name__ == '__main__':
    sys.exit(main())
