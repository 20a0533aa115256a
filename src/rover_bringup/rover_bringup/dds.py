"""The DDS discovery profile of the launcher's graph (no rclpy: environment only).

Fast DDS (the Jazzy default middleware) reads a default participant profile from the file
named by ``FASTRTPS_DEFAULT_PROFILES_FILE`` (Fast DDS 2.x; ``FASTDDS_DEFAULT_PROFILES_FILE``
in 3.x) when a process creates its first participant. ``config/fastdds_discovery.xml`` makes
the initial discovery announcements denser, so that a graph of one process per node finds
itself in about 1 s instead of waiting for the 3 s periodic announcement: the first step of
``--processes many`` comes 2.9 s after the start instead of 5.9 s. Its reliable writers also
send a heartbeat every 100 ms instead of every 3 s, so that what a paused reader missed is
repaired within a control period (real-time pauses, bench/faults.py). A user's own profile
file, or another middleware, is left alone.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Mapping

PROFILE_ENV = 'FASTRTPS_DEFAULT_PROFILES_FILE'
PROFILE_ENVS = (PROFILE_ENV, 'FASTDDS_DEFAULT_PROFILES_FILE')
FAST_DDS_RMWS = ('', 'rmw_fastrtps_cpp', 'rmw_fastrtps_dynamic_cpp')
PROFILE_NAME = 'fastdds_discovery.xml'


def profile_path() -> Path:
    """Return the discovery profile shipped in rover_bringup's config directory."""
    from rover_bringup.config import default_config_path
    return default_config_path(PROFILE_NAME)


def discovery_env(environ: Mapping[str, str] | None = None) -> dict[str, str]:
    """Return the variables to add to ``environ`` (default os.environ) for the profile.

    Empty when a profile file is already named, the middleware is not Fast DDS, or the
    profile file is missing.
    """
    env = os.environ if environ is None else environ
    if any(env.get(name) for name in PROFILE_ENVS):
        return {}
    if env.get('RMW_IMPLEMENTATION', '') not in FAST_DDS_RMWS:
        return {}
    path = profile_path()
    return {PROFILE_ENV: str(path)} if path.is_file() else {}


def use_fast_discovery() -> bool:
    """Add :func:`discovery_env` to os.environ; call before the process's first participant.

    Returns whether it was added. Processes started afterwards inherit it.
    """
    extra = discovery_env()
    os.environ.update(extra)
    return bool(extra)
