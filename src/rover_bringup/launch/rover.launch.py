r"""``ros2 launch rover_bringup rover.launch.py``: one rover's graph, for full ROS 2 installs.

    ros2 launch rover_bringup rover.launch.py [scenario:=FILE] [params:=FILE] \\
        [namespace:=/rover1] [clock:=lockstep|realtime] [record:=bags/run]

The six nodes of the graph table (and the recorder with ``record:=``), with their sections of
the params file and the scenario, as ``rover_bringup.launch_plan.plan`` lays them out. The
simulator ends the run (goal plus settle, or the duration) and exits; the launch then shuts
down. Its exit status: 0 when the simulator exited 0, else 1 (``ros2 launch`` can only
report 1 for a failure: launch sets it on an exception, which is how a non-zero simulator
exit is reported here, with the simulator's own code in the log).

Uses only launch and launch_ros public API. launch_ros is not on PyPI: where it is not
installed use the Python launcher instead (``python -m rover_bringup.launcher``).
"""
from __future__ import annotations

from pathlib import Path

from ament_index_python.packages import get_package_share_directory
from launch import LaunchContext, LaunchDescription
from launch.actions import (DeclareLaunchArgument, EmitEvent, LogInfo, OpaqueFunction,
                            RegisterEventHandler)
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.events.process import ProcessExited
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from rover_bringup.launch_plan import CLOCKS, plan

ARGUMENTS = ('scenario', 'params', 'namespace', 'clock', 'record')


def _config(name: str) -> Path:
    return Path(get_package_share_directory('rover_bringup')) / 'config' / name


class SimulatorFailed(RuntimeError):
    """The simulator exited with a non-zero code (launch then returns 1)."""


def _on_simulator_exit(event: ProcessExited, context: LaunchContext) -> list:
    if event.returncode != 0:
        raise SimulatorFailed(f'simulator exited with code {event.returncode}')
    return [LogInfo(msg='simulator: run over, shutting down'),
            EmitEvent(event=Shutdown(reason='simulator: run over'))]


def _nodes(context: LaunchContext) -> list:
    value = {a: LaunchConfiguration(a).perform(context) for a in ARGUMENTS}
    actions: list = []
    simulator = None
    for p in plan(params=value['params'], scenario=value['scenario'],
                  namespace=value['namespace'], clock=value['clock'], record=value['record']):
        node = Node(package=p.package, executable=p.executable, name=p.name,
                    namespace=p.namespace, parameters=[p.parameters] if p.parameters else [],
                    arguments=list(p.arguments), remappings=list(p.remappings), output='screen')
        actions.append(node)
        if p.name == 'simulator':
            simulator = node
    actions.append(RegisterEventHandler(OnProcessExit(target_action=simulator,
                                                      on_exit=_on_simulator_exit)))
    return actions


def generate_launch_description() -> LaunchDescription:
    """Declare the five arguments; the nodes are laid out once they are known."""
    return LaunchDescription([
        DeclareLaunchArgument('scenario', default_value=str(_config('scenario_paper.yaml')),
                              description='scenario YAML (start, goal, regions, landmarks)'),
        DeclareLaunchArgument('params', default_value=str(_config('params.yaml')),
                              description='ROS 2 params file of every node'),
        DeclareLaunchArgument('namespace', default_value='/',
                              description="the rover's namespace (every node and topic)"),
        DeclareLaunchArgument('clock', default_value='lockstep', choices=list(CLOCKS),
                              description='lockstep (as fast as the graph) or realtime'),
        DeclareLaunchArgument('record', default_value='',
                              description='record every graph topic: x.mcap or a bag directory'),
        OpaqueFunction(function=_nodes),
    ])
