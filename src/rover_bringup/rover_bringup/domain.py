"""A private ROS domain per run: two runs on one machine never see each other.

ROS 2 without SROS2 lets every participant on a DDS domain publish on any topic, and the
default domain 0 is shared by everything on the network. The launcher therefore runs its
graph on a domain of its own unless the user chose one:

* ``--domain N`` uses domain N;
* a ``ROS_DOMAIN_ID`` already set in the environment is the user's choice and is used;
* otherwise a free domain in ``AUTO_RANGE`` is claimed: free means no other launcher holds
  its lock file and no DDS participant of this machine has bound its first unicast
  metatraffic ports (Fast DDS: 7410 + 250 d + 2 i for participant i, the RTPS port
  mapping); the lock is held until the run ends, so two launchers starting together get
  two domains.

The domain is printed and recorded in the summary; to look at a running graph, export that
``ROS_DOMAIN_ID`` (with ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` where the launcher set
it). A foreign participant that joins the domain on purpose is caught by the graph's
foreign-publisher checks (``rover_common.intruders``).
"""
from __future__ import annotations

import fcntl
import os
import socket
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Mapping

AUTO_RANGE = range(1, 100)  # ours: 0 is everyone's default; 100+ is left to test suites
MAX_DOMAIN_ID = 232  # the largest ROS_DOMAIN_ID (101 is the largest safe one on Linux)
PORT_BASE, DOMAIN_GAIN, OFFSET_D1, PARTICIPANT_GAIN = 7400, 250, 10, 2  # RTPS port mapping
PROBED_PARTICIPANTS = 8  # participant ids whose port is probed per domain
LOCK_DIR = Path(tempfile.gettempdir()) / 'rover_domains'


class DomainError(ValueError):
    """No domain could be claimed, or the one asked for is invalid."""


@dataclass
class DomainClaim:
    """The run's domain, where it came from (``--domain``, ``ROS_DOMAIN_ID``, ``auto``)."""

    domain_id: int
    source: str
    _lock: IO[bytes] | None = field(default=None, repr=False)

    def release(self) -> None:
        """Give the domain back (the lock file); idempotent."""
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def summary(self) -> dict[str, object]:
        """Return what the summary JSON records."""
        return {'domain_id': self.domain_id, 'source': self.source}


def unicast_port(domain_id: int, participant: int = 0) -> int:
    """Return the unicast metatraffic port of ``participant`` on ``domain_id`` (RTPS)."""
    return PORT_BASE + DOMAIN_GAIN * domain_id + OFFSET_D1 + PARTICIPANT_GAIN * participant


def domain_in_use(domain_id: int) -> bool:
    """Return True when a DDS participant on this machine has bound one of its first ports."""
    for i in range(PROBED_PARTICIPANTS):
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            try:
                s.bind(('0.0.0.0', unicast_port(domain_id, i)))
            except OSError:
                return True
    return False


def lock_domain(domain_id: int) -> IO[bytes] | None:
    """Take this machine's lock on ``domain_id`` (held while the file stays open); None if held."""
    LOCK_DIR.mkdir(parents=True, exist_ok=True)
    fh = open(LOCK_DIR / f'{domain_id}.lock', 'ab')  # noqa: SIM115 - held for the run
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fh.close()
        return None
    return fh


def claim_domain(requested: int | None = None,
                 env: Mapping[str, str] | None = None) -> DomainClaim:
    """Return the run's domain: ``requested``, else the environment's, else a free one."""
    env = os.environ if env is None else env
    if requested is not None:
        if not 0 <= requested <= MAX_DOMAIN_ID:
            raise DomainError(f'--domain {requested}: a ROS domain id is 0..{MAX_DOMAIN_ID}')
        return DomainClaim(requested, '--domain')
    given = env.get('ROS_DOMAIN_ID', '').strip()
    if given:
        try:
            value = int(given)
        except ValueError:
            raise DomainError(f'ROS_DOMAIN_ID={given[:20]!r} is not an integer') from None
        if not 0 <= value <= MAX_DOMAIN_ID:
            raise DomainError(f'ROS_DOMAIN_ID={value}: a ROS domain id is 0..{MAX_DOMAIN_ID}')
        return DomainClaim(value, 'ROS_DOMAIN_ID')
    n = len(AUTO_RANGE)
    start = os.getpid() % n
    for j in range(n):
        d = AUTO_RANGE[(start + j) % n]
        fh = lock_domain(d)
        if fh is None:
            continue
        if domain_in_use(d):
            fh.close()
            continue
        return DomainClaim(d, 'auto', fh)
    raise DomainError(f'no free ROS domain in {AUTO_RANGE.start}..{AUTO_RANGE.stop - 1}; '
                      f'pass --domain N')
