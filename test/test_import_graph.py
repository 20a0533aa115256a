"""Imports between the modules of ``src/`` form no cycle, and point one way in the cores.

The graph is read from the source with ``ast`` (nothing is imported): every ``import`` and
``from ... import`` statement anywhere in a module (top level, inside functions, under
``if TYPE_CHECKING:``), relative imports resolved against the module's package. An edge goes
to the most specific module of ``src/`` the statement names (``from rover_common import
paper`` is an edge to ``rover_common.paper``); imports of anything outside ``src/`` are
ignored. Every package of every ``src/<dir>/`` is covered, so a new one is checked too.
Late bindings by name (the graph table's ``'module:attribute'`` references) are not imports
and are not edges.
"""
from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / 'src'

# The algorithm packages: a core (any other module) <- settings <- stepper <- node.
ALGORITHM_PACKAGES = ('rover_sim', 'rover_observer', 'rover_guidance', 'rover_slam',
                      'rover_control')


def _modules() -> dict[str, Path]:
    """Dotted module name -> file, for every package found under ``src/<dir>/``."""
    out: dict[str, Path] = {}
    for init in sorted(SRC.glob('*/*/__init__.py')):
        root = init.parent.parent
        for path in sorted(init.parent.rglob('*.py')):
            parts = list(path.relative_to(root).with_suffix('').parts)
            if parts[-1] == '__init__':
                parts.pop()
            out['.'.join(parts)] = path
    return out


def _imports(name: str, path: Path, known: set[str]) -> set[str]:
    """Return the modules of ``known`` that module ``name`` (file ``path``) imports."""
    is_package = path.name == '__init__.py'
    package = name if is_package else name.rpartition('.')[0]
    found: set[str] = set()

    def most_specific(dotted: str) -> str | None:
        while dotted and dotted not in known:
            dotted = dotted.rpartition('.')[0]
        return dotted or None

    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split('.')
                base = base[:len(base) - (node.level - 1)] if node.level > 1 else base
                prefix = '.'.join(base + ([node.module] if node.module else []))
            else:
                prefix = node.module or ''
            targets = [f'{prefix}.{alias.name}' for alias in node.names] or [prefix]
        for target in targets:
            module = most_specific(target)
            if module is not None and module != name:
                found.add(module)
    return found


def import_graph() -> dict[str, set[str]]:
    """Return module -> the ``src/`` modules it imports."""
    modules = _modules()
    known = set(modules)
    return {name: _imports(name, path, known) for name, path in modules.items()}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle as ``[a, b, ..., a]``, or None (iterative depth-first search)."""
    state: dict[str, int] = {}  # 1 = on the current path, 2 = done
    for start in sorted(graph):
        if state.get(start):
            continue
        path = [start]
        stack = [iter(sorted(graph[start]))]
        state[start] = 1
        while stack:
            nxt = next(stack[-1], None)
            if nxt is None:
                state[path.pop()] = 2
                stack.pop()
            elif state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            elif not state.get(nxt):
                state[nxt] = 1
                path.append(nxt)
                stack.append(iter(sorted(graph[nxt])))
    return None


def test_the_graph_covers_every_package_in_src() -> None:
    graph = import_graph()
    packages = {name.partition('.')[0] for name in graph}
    on_disk = {p.parent.name for p in SRC.glob('*/*/__init__.py')}
    assert packages == on_disk
    assert {'rover_common', 'rover_bringup', *ALGORITHM_PACKAGES} <= packages
    # the parser sees relative, function-level and TYPE_CHECKING imports alike
    assert 'rover_common.params' in graph['rover_sim.settings']


def test_no_import_cycle_in_src() -> None:
    cycle = find_cycle(import_graph())
    assert cycle is None, 'import cycle: ' + ' -> '.join(cycle or [])


def test_find_cycle_reports_the_cycle() -> None:
    graph = {'a': {'b'}, 'b': {'c'}, 'c': {'a', 'd'}, 'd': set()}
    assert find_cycle(graph) == ['a', 'b', 'c', 'a']
    assert find_cycle({'a': {'b'}, 'b': set()}) is None


def _layer(module: str) -> int:
    leaf = module.rpartition('.')[2]
    if leaf.endswith('_node'):
        return 3
    return {'settings': 1, 'stepper': 2}.get(leaf, 0)


def test_algorithm_packages_depend_one_way() -> None:
    """Cores <- settings <- stepper <- node; no package imports rover_bringup or a sibling."""
    graph = import_graph()
    layers = ('core', 'settings', 'stepper', 'node')
    wrong = []
    for module, imported in sorted(graph.items()):
        package = module.partition('.')[0]
        if package not in ALGORITHM_PACKAGES:
            continue
        for other in sorted(imported):
            other_package = other.partition('.')[0]
            if other_package == package:
                if _layer(other) > _layer(module):
                    wrong.append(f'{module} ({layers[_layer(module)]}) imports {other} '
                                 f'({layers[_layer(other)]})')
            elif other_package != 'rover_common':
                wrong.append(f'{module} imports {other}')
    assert not wrong, '\n'.join(wrong)


def test_rover_common_imports_only_itself_and_the_generic_bag_library() -> None:
    """rover_common sits under every rover package; below it only rover_bag (no rover_*)."""
    graph = import_graph()
    wrong = [f'{m} imports {o}' for m, imported in sorted(graph.items())
             if m.startswith('rover_common.') for o in sorted(imported)
             if not o.startswith(('rover_common', 'rover_bag.strict_yaml'))]
    assert not wrong, '\n'.join(wrong)


def test_rover_bag_imports_no_rover_package() -> None:
    graph = import_graph()
    wrong = [f'{m} imports {o}' for m, imported in sorted(graph.items())
             if m.startswith('rover_bag') for o in sorted(imported)
             if o.startswith('rover_') and not o.startswith('rover_bag')]
    assert not wrong, '\n'.join(wrong)
