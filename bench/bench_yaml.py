"""Strict YAML load time: libyaml against the pure-Python loader, on a dense scenario.

Not a test: prints numbers only. Writes a scenario of ``--landmarks`` landmarks all in view
(``test/support/processes.dense_scenario``, the one ``bench/faults.py``'s "landmarks in
view" row uses), then loads it with ``rover_bag.strict_yaml.load`` through libyaml (the
default when PyYAML has it) and through the pure-Python loader (``HAVE_LIBYAML`` False),
and with PyYAML's own ``CSafeLoader`` (no strict checks) for scale. Each is timed
``--repeat`` times; the best CPU time (``time.process_time``: steadier than wall time on a
loaded machine) and its wall time are printed, then the pure/libyaml ratio. Last, the time
of ``load_scenario`` read twice (the second read parses nothing: the same bytes).

Run: ``source setup.bash && python bench/bench_yaml.py [--landmarks 10000]``.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable

import yaml

from rover_bag import strict_yaml
from rover_common.scenario import load_scenario

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / 'test'))  # test/support
from support.processes import dense_scenario  # noqa: E402


def best(action: Callable[[], object], repeat: int) -> tuple[float, float]:
    """Return the best (CPU s, wall s) of ``repeat`` calls, by CPU time."""
    runs = []
    for _ in range(repeat):
        cpu0, wall0 = time.process_time(), time.perf_counter()
        action()
        runs.append((time.process_time() - cpu0, time.perf_counter() - wall0))
    return min(runs)


def strict(text: bytes, fast: bool) -> Callable[[], object]:
    """Return a call of strict_yaml.load on ``text`` through libyaml or the pure loader."""
    def load() -> object:
        saved = strict_yaml.HAVE_LIBYAML
        strict_yaml.HAVE_LIBYAML = fast
        try:
            return strict_yaml.load(text)
        finally:
            strict_yaml.HAVE_LIBYAML = saved
    return load


def main() -> int:
    """Print the load times and the ratio."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--landmarks', type=int, default=10_000)
    ap.add_argument('--repeat', type=int, default=3)
    args = ap.parse_args()
    if not strict_yaml.HAVE_LIBYAML:
        print('PyYAML has no libyaml here: strict_yaml uses its pure-Python loader only')
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        path = dense_scenario(Path(tmp) / 'dense.yaml', args.landmarks, 1.8)
        text = path.read_bytes()
        assert strict(text, True)() == strict(text, False)(), 'the two parsers differ'
        print(f'scenario of {args.landmarks} landmarks, {len(text)} bytes; best of '
              f'{args.repeat} (CPU s / wall s)')
        fast = best(strict(text, True), args.repeat)
        pure = best(strict(text, False), args.repeat)
        plain = best(lambda: yaml.load(text, Loader=yaml.CSafeLoader), args.repeat)
        print(f'  strict_yaml, libyaml:      {fast[0]:7.3f} / {fast[1]:7.3f}')
        print(f'  strict_yaml, pure Python:  {pure[0]:7.3f} / {pure[1]:7.3f}')
        print(f'  yaml.CSafeLoader (as is):  {plain[0]:7.3f} / {plain[1]:7.3f}')
        print(f'load-time ratio pure / libyaml: {pure[0] / fast[0]:.1f} (CPU), '
              f'{pure[1] / fast[1]:.1f} (wall)')
        first = best(lambda: load_scenario(path), 1)
        again = best(lambda: load_scenario(path), 1)
        print(f'load_scenario: first {first[0]:.3f} s CPU, the same file again '
              f'{again[0]:.4f} s (parsed once)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
