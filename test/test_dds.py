"""The launcher's Fast DDS discovery profile (rover_bringup.dds): when it applies, what it sets."""
from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from rover_bringup import dds

NS = {'p': 'http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles'}


def test_profile_is_a_default_participant_profile_with_dense_initial_announcements() -> None:
    root = ET.parse(dds.profile_path()).getroot()
    participant = root.find('p:participant', NS)
    assert participant is not None and participant.get('is_default_profile') == 'true'
    initial = participant.find('p:rtps/p:builtin/p:discovery_config/p:initialAnnouncements', NS)
    assert initial is not None
    count = int(initial.findtext('p:count', namespaces=NS))
    period_s = (int(initial.findtext('p:period/p:sec', namespaces=NS))
                + int(initial.findtext('p:period/p:nanosec', namespaces=NS)) * 1e-9)
    assert count * period_s == pytest.approx(3.0)  # covers the node processes' start-up
    assert period_s <= 0.1  # no sparser than Fast DDS's default 100 ms
    # nothing but the initial announcements is changed
    config = participant.find('p:rtps/p:builtin/p:discovery_config', NS)
    assert [c.tag.split('}')[1] for c in config] == ['initialAnnouncements']


def test_profile_gives_reliable_writers_a_heartbeat_within_a_control_period() -> None:
    root = ET.parse(dds.profile_path()).getroot()
    writer = root.find('p:data_writer', NS)
    assert writer is not None and writer.get('is_default_profile') == 'true'
    hb = writer.find('p:times/p:heartbeatPeriod', NS)
    assert hb is not None
    period_s = (int(hb.findtext('p:sec', namespaces=NS))
                + int(hb.findtext('p:nanosec', namespaces=NS)) * 1e-9)
    assert period_s == pytest.approx(0.1)  # the paper's dT is 0.09 s
    assert [c.tag.split('}')[1] for c in writer] == ['times']  # nothing else changed


@pytest.mark.parametrize('env, applies', [
    ({}, True),
    ({'RMW_IMPLEMENTATION': 'rmw_fastrtps_cpp'}, True),
    ({'RMW_IMPLEMENTATION': 'rmw_cyclonedds_cpp'}, False),
    ({'FASTRTPS_DEFAULT_PROFILES_FILE': '/mine.xml'}, False),
    ({'FASTDDS_DEFAULT_PROFILES_FILE': '/mine.xml'}, False),
])
def test_discovery_env_leaves_a_users_profile_and_other_middleware_alone(
        env: dict[str, str], applies: bool) -> None:
    got = dds.discovery_env(env)
    assert got == ({dds.PROFILE_ENV: str(dds.profile_path())} if applies else {})


def test_use_fast_discovery_sets_the_variable_once(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in (*dds.PROFILE_ENVS, 'RMW_IMPLEMENTATION'):
        monkeypatch.setenv(name, 'x')  # recorded, so that monkeypatch restores what was there
        monkeypatch.delenv(name)
    assert dds.use_fast_discovery() is True
    import os
    assert os.environ[dds.PROFILE_ENV] == str(dds.profile_path())
    assert dds.use_fast_discovery() is False  # already set: left as it is
