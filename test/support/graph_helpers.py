"""Shared by the graph tests: the short scenarios, and a minimal recorded run of the graph.

:func:`scenario_text` is the short scenario of test_graph.py, test_namespaces.py and
support/short_run.py (a start just before a rough disc, a few landmarks in view).
:func:`record_graph_run` runs the six nodes and a :class:`~rover_bag.Recorder` in one executor (the
launcher without its monitor; a test fixture, not a tool).
"""
from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any, Mapping, Sequence

import yaml

from rover_bag import Recorder, RecorderOptions, WriterOptions
from rover_bringup.recording import GRAPH_TOPICS, LOG_TIME
from rover_bringup.replay_offline import (discovery_env, init_context, shutdown, spin_until,
                                          typed_params)
from rover_bringup.run_context import (OVERRIDES_KEY, PARAMS_KEY, RUN_METADATA, SCENARIO_KEY,
                                       load_run_context)
from rover_common import graph

ROOT = Path(__file__).resolve().parents[2]
PARAMS = ROOT / 'src' / 'rover_bringup' / 'config' / 'params.yaml'
FOUR_LANDMARKS = ((1.6, 1.9), (2.6, 4.6), (3.6, 2.3), (4.4, 5.0))
# The paper's rough disc moved near the start (detection after ~9 s from x0 = 1.3 m).
ROUGH_DISC = {'x_m': 2.15, 'y_m': 3.1917, 'radius_m': 0.5, 'strength_c_c': 1.5,
              'sharpness_l_c': 40.0}


def scenario_text(*, name: str, seed: int, duration_s: float, start: Sequence[float],
                  rough: Mapping[str, float] = ROUGH_DISC,
                  landmarks: Sequence[Sequence[float]] = FOUR_LANDMARKS) -> str:
    """Return a scenario file: ``start``, the goal (7, 4), one rough disc, landmarks."""
    doc = {'scenario': {'name': name, 'seed': seed, 'start': [float(v) for v in start],
                        'goal': [7.0, 4.0], 'duration_s': float(duration_s),
                        'rough_regions': [dict(rough)],
                        'landmarks': [[float(v) for v in p] for p in landmarks]}}
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


def write_scenario(path: Path, *, name: str = 'test_short', seed: int = 7, x0: float = 1.3,
                   duration_s: float = 27.0) -> Path:
    """Return the short scenario (start (x0, 3.05, 0)) written to ``path``."""
    path.write_text(scenario_text(name=name, seed=seed, duration_s=duration_s,
                                  start=(x0, 3.05, 0.0)))
    return path


def record_graph_run(path: str | Path, *, params: str | Path, scenario: str | Path | None,
                     overrides: Mapping[str, Mapping[str, Any]] | None = None,
                     wall_timeout_s: float = 60.0, isolate: bool = True) -> dict[str, Any]:
    """Run the six nodes + a recorder in one executor until the simulator's duration (lockstep).

    The bag gets the ``rover_run`` metadata record (params/scenario text). Returns
    ``{'steps': published steps, 'counts': recorded per topic, 'finished': bool}``.
    """
    from rclpy.executors import SingleThreadedExecutor

    ctx_info = load_run_context(None, params=params,
                                scenario=scenario if scenario is not None else '',
                                overrides=overrides)
    meta = {PARAMS_KEY: ctx_info.params_text, SCENARIO_KEY: ctx_info.scenario_text or ''}
    if ctx_info.overrides:
        meta[OVERRIDES_KEY] = yaml.safe_dump(ctx_info.overrides)
    step_topics = [t for t in GRAPH_TOPICS if t != graph.default_name('clock')]
    nodes: list[Any] = []
    executor = None
    recorder = None
    with tempfile.TemporaryDirectory(prefix='rover_record_') as tmp:
        params_path, scenario_path = ctx_info.write(tmp)
        with discovery_env(isolate):
            ctx = init_context(params_path)
        try:
            with discovery_env(isolate):
                built = {}
                for name, entry in graph.NODES.items():
                    over = dict(ctx_info.overrides.get(name, {}))
                    over['scenario_file'] = str(scenario_path) if scenario_path else ''
                    if name == 'simulator':
                        over['clock_mode'] = 'lockstep'
                    built[name] = entry.node_class()(
                        context=ctx, parameter_overrides=typed_params(name, over))
                    nodes.append(built[name])
                recorder = Recorder.create(path, dict(GRAPH_TOPICS), context=ctx,
                                           options=RecorderOptions(
                                               qos_depth=1000, log_time=LOG_TIME,
                                               writer=WriterOptions(overwrite=True)))
                recorder.add_metadata(RUN_METADATA, meta)
            # Not the EventsExecutor: in this rclpy it fails (SystemError) on subscriptions
            # whose callback takes the message info, as the recorder's do.
            executor = SingleThreadedExecutor(context=ctx)
            for n in [*nodes, recorder.node]:
                executor.add_node(n)
            sim = built['simulator']
            finished = spin_until(executor, lambda: sim.finished, wall_timeout_s, 0.05)
            steps = int(sim.stats()['published_steps'])
            spin_until(executor, lambda: all(recorder.counts().get(t, 0) >= steps
                                             for t in step_topics), 5.0, 0.02)
            counts = recorder.counts()
        finally:
            if recorder is not None:
                recorder.close()
            shutdown(ctx, executor, nodes)
    return {'steps': steps, 'counts': counts, 'finished': finished}
