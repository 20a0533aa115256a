"""The committed Foxglove layout is the one the module builds, and every path in it exists."""
from __future__ import annotations

import json
from typing import Any, Iterator

from rover_bag.reader import get_message_class
from rover_bringup.foxglove_layout import LAYOUT_PATH, layout_json
from rover_bringup.markers import VIZ_TOPICS
from rover_common import graph

TOPICS = graph.topics_of_type()  # every recorded topic: the graph's and the marker scenes


def _walk(node: Any) -> Iterator[dict[str, Any]]:
    if isinstance(node, dict):
        yield node
        for v in node.values():
            yield from _walk(v)
    elif isinstance(node, list):
        for v in node:
            yield from _walk(v)


def test_committed_layout_is_generated() -> None:
    assert LAYOUT_PATH.read_text() == layout_json(), \
        'regenerate with: python -m rover_bringup.foxglove_layout'


def test_every_topic_and_field_of_the_layout_exists() -> None:
    doc = json.loads(LAYOUT_PATH.read_text())
    panels = [n for n in _walk(doc) if n.get('type') == 'panel']
    assert sorted(p['panelType'] for p in panels) == ['Plot', 'Plot', 'Plot', 'ThreeDee']
    three_d = next(p for p in panels if p['panelType'] == 'ThreeDee')
    assert set(three_d['config']['topics']) == set(VIZ_TOPICS) | {'/slam/pose'}
    assert three_d['config']['followTf'] == 'map'
    paths = [s['value'] for p in panels if p['panelType'] == 'Plot' for s in p['config']['paths']]
    assert (
        '/observer/rough_terrain.vector.y' in paths and '/observer/rough_terrain.vector.z' in paths
    )
    for path in paths:
        topic, *fields = path.split('.')
        value = get_message_class(TOPICS[topic])()
        for f in fields:
            value = getattr(value, f)  # raises if the field does not exist
        assert isinstance(value, float), path
