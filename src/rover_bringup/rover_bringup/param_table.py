"""Print the parameter table (markdown) of every node from its ParamSpecs and params.yaml.

    python -m rover_bringup.param_table [--params P]

The README's parameter table is this command's output; a test checks they agree.
"""
from __future__ import annotations

import argparse
import sys

from rover_bringup.config import NODE_SPECS, ROS_BUILTINS, default_config_path
from rover_common.params import load_params_file, node_params


def _fmt(v: object) -> str:
    if isinstance(v, float):
        return f'{v:.6g}'
    if isinstance(v, list):
        return '[' + ', '.join(_fmt(x) for x in v) + ']'
    return str(v)


def table(params_path: str) -> str:
    """Return the README's parameter table (Markdown) for the file ``params_path``."""
    params = load_params_file(params_path)
    lines = ['| node | parameter | value in params.yaml | source | meaning |',
             '|---|---|---|---|---|']
    for node, specs in NODE_SPECS.items():
        values = {k: v for k, v in node_params(params, node).items() if k not in ROS_BUILTINS}
        for s in specs:
            v = values.get(s.name, s.default)
            lines.append(f'| {node} | `{s.name}` | {_fmt(v)} | {s.source} | {s.description} |')
    return '\n'.join(lines)


def main(argv: list[str] | None = None) -> int:
    """Print the parameter table from the command line; return the exit status."""
    ap = argparse.ArgumentParser(prog='param_table')
    ap.add_argument('--params', default=str(default_config_path('params.yaml')))
    args = ap.parse_args(argv)
    print(table(args.params))
    return 0


if __name__ == '__main__':
    sys.exit(main())
