"""Cores stay free of rclpy.

The algorithms, settings/steppers and the headless runner import without it.
rover_common/ros.py is the nodes' support module (the only rclpy module of rover_common) and is
deliberately not in this list.
"""
from __future__ import annotations

import subprocess
import sys

CORE_MODULES = (
    'rover_sim.terrain', 'rover_sim.dynamics', 'rover_sim.sensor', 'rover_sim.settings',
    'rover_sim.stepper',
    'rover_observer.dac', 'rover_observer.settings', 'rover_observer.stepper',
    'rover_guidance.config', 'rover_guidance.fields', 'rover_guidance.hazards',
    'rover_guidance.goal_capture', 'rover_guidance.guidance', 'rover_guidance.settings',
    'rover_guidance.stepper',
    'rover_slam.models', 'rover_slam.association', 'rover_slam.landmark_map',
    'rover_slam.filter', 'rover_slam.settings', 'rover_slam.stepper', 'rover_common.angles',
    'rover_control.di', 'rover_control.settings', 'rover_control.stepper',
    'rover_common.params', 'rover_common.scenario', 'rover_common.codec', 'rover_common.sync',
    'rover_common.graph', 'rover_common.messages', 'rover_common.wire', 'rover_common.run_end',
    'rover_common.paper', 'rover_common.names', 'rover_common.intruders',
    'rover_bringup.run.plan',
    'rover_bringup.headless', 'rover_bringup.runner', 'rover_bringup.config',
)


def test_core_modules_do_not_import_rclpy() -> None:
    code = ('import importlib, sys\n'
            f'for m in {CORE_MODULES!r}:\n'
            '    importlib.import_module(m)\n'
            "bad = sorted(k for k in sys.modules if k == 'rclpy' or k.startswith('rclpy.'))\n"
            'print(",".join(bad))\n')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '', f'cores pulled in rclpy: {out.stdout.strip()}'
