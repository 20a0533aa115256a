"""The README stays true: its parameter table is the one the code generates."""
from __future__ import annotations

from pathlib import Path

from rover_bringup.config import NODE_SPECS, default_config_path
from rover_bringup.param_table import document

README = Path(__file__).resolve().parent.parent / 'README.md'


def test_parameter_reference_matches_code() -> None:
    text = (README.parent / 'docs' / 'parameters.md').read_text()
    assert text == document(str(default_config_path('params.yaml'))), \
        'docs/parameters.md is stale: python -m rover_bringup.param_table > docs/parameters.md'


def test_every_parameter_is_marked_paper_or_ours() -> None:
    for node, specs in NODE_SPECS.items():
        for s in specs:
            assert s.source in ('paper', 'ours'), f'{node}.{s.name} has source {s.source!r}'
            assert s.description, f'{node}.{s.name} has no description'


def test_readme_names_every_topic() -> None:
    from rover_bringup.recording import GRAPH_TOPICS
    text = README.read_text()
    for topic in GRAPH_TOPICS:
        assert f'`{topic}`' in text, f'topic {topic} missing from the README topic table'
