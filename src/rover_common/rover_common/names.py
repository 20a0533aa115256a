"""ROS names (pure: no rclpy): namespaces, topic names resolved in them, name lists.

The topic table's names are relative (``rover_common.graph``); a run's namespace moves a
whole rover ('/rover1/slam/pose').
"""
from __future__ import annotations


def resolve_topic(namespace: str, name: str) -> str:
    """Return the fully qualified name of a relative topic ``name`` in ``namespace``.

    No remapping: ('/', 'slam/pose') -> '/slam/pose', ('/rover1', 'slam/pose') ->
    '/rover1/slam/pose'; an absolute ``name`` is returned as it is.
    """
    if name.startswith('/'):
        return name
    ns = normalize_namespace(namespace)
    return ('' if ns == '/' else ns) + '/' + name


def normalize_namespace(namespace: str | None) -> str:
    """Return the namespace in canonical form: '' / None / '/' -> '/'; '/rover1/' -> '/rover1'.

    'rover1' also gives '/rover1'. Raises ValueError when it is not a valid ROS namespace
    (alphanumerics and '_' in '/'-separated tokens, a token not starting with a digit).
    """
    text = (namespace or '').strip()
    tokens = [t for t in text.strip('/').split('/') if t] if text.strip('/') else []
    for t in tokens:
        if not (t.replace('_', 'a').isalnum() and t.isascii()) or t[0].isdigit():
            raise ValueError(f'namespace {namespace!r} is not a valid ROS namespace '
                             f'(token {t!r})')
    if text.strip('/') and '//' in text.strip('/'):
        raise ValueError(f'namespace {namespace!r} has an empty token')
    return '/' + '/'.join(tokens)


def parse_names(text: str) -> list[str]:
    """Split a node-name list in a string parameter: 'a, b,c' -> ['a', 'b', 'c']."""
    return [n.strip() for n in text.split(',') if n.strip()]
