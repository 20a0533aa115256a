"""Test helpers: an isolated rclpy context + executor with bounded, steady-clock waits."""

from __future__ import annotations

import itertools
import os
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Callable, Iterator

import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from rover_bringup.domain import lock_domain
from support.domains import worker_slice

__all__ = ['RosTestEnv', 'ros_test_env', 'unique_domain_id']

_counter = itertools.count()


def unique_domain_id(low: int = 40, high: int = 60) -> int:
    """Return a domain id in ``[low, high]`` differing between calls and processes.

    Under pytest-xdist from this worker's share of them only (support/domains.py).
    """
    ids = worker_slice(low, high)
    return ids[(os.getpid() * 7 + next(_counter)) % len(ids)]


@dataclass
class RosTestEnv:
    """An isolated rclpy context with its executor and the nodes made in it."""

    context: Context
    executor: SingleThreadedExecutor
    domain_id: int
    nodes: list[Node] = field(default_factory=list)

    def node(self, name: str) -> Node:
        """Return a node of this context (added to the executor)."""
        node = rclpy.create_node(name, context=self.context)
        self.executor.add_node(node)
        self.nodes.append(node)
        return node

    def spin_until(self, condition: Callable[[], bool], timeout_s: float) -> bool:
        """Spin until ``condition()`` or the deadline; returns the final condition."""
        deadline = time.monotonic() + timeout_s
        while not condition():
            if time.monotonic() >= deadline:
                return condition()
            self.executor.spin_once(timeout_sec=0.05)
        return True

    def spin_for(self, duration_s: float) -> None:
        """Spin for a bounded time (to drain in-flight messages before a negative check)."""
        deadline = time.monotonic() + duration_s
        while time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.02)


@contextmanager
def ros_test_env(*, domain_id: int | None = None) -> Iterator[RosTestEnv]:
    """Fresh context on a (unique) domain, LOCALHOST discovery; all torn down on exit.

    Sets ``ROS_DOMAIN_ID`` and ``ROS_AUTOMATIC_DISCOVERY_RANGE`` in ``os.environ`` for the
    duration (so subprocesses started inside inherit them) and restores them afterwards.
    """
    did = unique_domain_id() if domain_id is None else domain_id
    lock = lock_domain(did)  # a launcher claiming its own domain then skips this one
    for _ in range(20 if domain_id is None else 0):  # held by a launcher: take another one
        if lock is not None:
            break
        did = unique_domain_id()
        lock = lock_domain(did)  # a launcher claiming its own domain then skips this one
    try:
        with _ros_env(did) as env:
            yield env
    finally:
        if lock is not None:
            lock.close()


@contextmanager
def _ros_env(did: int) -> Iterator[RosTestEnv]:
    saved = {k: os.environ.get(k) for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')}
    os.environ['ROS_DOMAIN_ID'] = str(did)
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    context = Context()
    rclpy.init(context=context, domain_id=did, signal_handler_options=SignalHandlerOptions.NO)
    executor = SingleThreadedExecutor(context=context)
    env = RosTestEnv(context=context, executor=executor, domain_id=did)
    try:
        yield env
    finally:
        for node in env.nodes:
            executor.remove_node(node)
            node.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown(context=context)
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
