"""The launcher's private ROS domain (rover_bringup.domain)."""
from __future__ import annotations

import socket

import pytest

from rover_bringup import domain
from rover_bringup.domain import DomainError, claim_domain, unicast_port


def test_rtps_port_mapping() -> None:
    assert unicast_port(0) == 7410 and unicast_port(42) == 17910 and unicast_port(1, 3) == 7666


def test_an_explicit_choice_wins() -> None:
    assert claim_domain(7, {'ROS_DOMAIN_ID': '3'}).summary() == {
        'domain_id': 7, 'source': '--domain'}
    assert claim_domain(None, {'ROS_DOMAIN_ID': '3'}).summary() == {
        'domain_id': 3, 'source': 'ROS_DOMAIN_ID'}


@pytest.mark.parametrize('requested, env, message', [
    (300, {}, '--domain 300: a ROS domain id is 0..232'),
    (None, {'ROS_DOMAIN_ID': 'x' * 500}, 'is not an integer'),
    (None, {'ROS_DOMAIN_ID': '999'}, 'ROS_DOMAIN_ID=999'),
])
def test_bad_domains_are_one_line_errors(requested: int | None, env: dict[str, str],
                                         message: str) -> None:
    with pytest.raises(DomainError) as err:
        claim_domain(requested, env)
    assert message in str(err.value) and len(str(err.value)) < 200


def test_two_claims_get_two_domains_and_a_bound_port_is_skipped(
        tmp_path: object, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(domain, 'LOCK_DIR', tmp_path)
    monkeypatch.setattr(domain, 'AUTO_RANGE', range(60, 64))
    monkeypatch.setattr(domain.os, 'getpid', lambda: 0)  # start at 60
    busy = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    busy.bind(('0.0.0.0', unicast_port(60, 2)))  # a participant on domain 60
    try:
        a = claim_domain(None, {})
        b = claim_domain(None, {})
        assert (a.domain_id, b.domain_id, a.source) == (61, 62, 'auto')
        a.release()
        c = claim_domain(None, {})
        assert c.domain_id == 61  # released: free again
        b.release()
        c.release()
    finally:
        busy.close()


def test_no_free_domain_is_an_error(tmp_path: object, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(domain, 'LOCK_DIR', tmp_path)
    monkeypatch.setattr(domain, 'AUTO_RANGE', range(70, 71))
    held = claim_domain(None, {})
    try:
        with pytest.raises(DomainError, match='no free ROS domain in 70..70; pass --domain N'):
            claim_domain(None, {})
    finally:
        held.release()
