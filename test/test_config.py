"""Parameter files, scenario files, per-node settings builders and the message codec."""
from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from rover_bringup import headless
from rover_bringup.config import NODE_SPECS, ROS_BUILTINS, RunError, parse_overrides, resolve_all
from rover_common import codec
from rover_common.params import ParamError, ParamSpec, load_params_file, node_params, resolve
from rover_common.scenario import ScenarioError, load_scenario, scenario_from_mapping
from rover_control.di import ControlError
from rover_control.settings import CONTROLLER_SPECS, build_controller
from rover_guidance.config import AvoidanceMode, GuidanceError
from rover_guidance.settings import GUIDANCE_SPECS, build_guidance
from rover_observer.dac import ObserverError
from rover_observer.settings import OBSERVER_SPECS, build_observer
from rover_sim import settings as sim_settings
from rover_sim.dynamics import DynamicsError
from rover_sim.sensor import SensorError
from rover_sim.settings import SIM_SPECS, SENSOR_SPECS, SettingsError, build_sensor, build_sim
from rover_sim.terrain import TerrainError

CONFIG = Path(__file__).resolve().parent.parent / 'src' / 'rover_bringup' / 'config'
PARAMS = CONFIG / 'params.yaml'
SCENARIO = CONFIG / 'scenario_paper.yaml'


# ------------------------------------------------------------------ params.yaml -------

def test_params_file_sections_cover_every_node():
    params = load_params_file(PARAMS)
    assert set(params) == set(NODE_SPECS) | {'/**'}
    assert params['/**'] == {'dt_s': 0.09, 'use_sim_time': True, 'foreign_publishers': 'report'}
    # the wildcard is folded into each node
    for node in NODE_SPECS:
        assert params[node]['dt_s'] == 0.09


@pytest.mark.parametrize('node', sorted(NODE_SPECS))
def test_every_node_section_resolves_strictly(node):
    params = load_params_file(PARAMS)
    raw = {k: v for k, v in node_params(params, node).items() if k not in ROS_BUILTINS}
    names = {s.name for s in NODE_SPECS[node]}
    assert set(raw) <= names, f'unknown keys in {node}: {set(raw) - names}'
    values = resolve(NODE_SPECS[node], raw, strict=True)
    # what the file says is what the node gets (ints in the file become floats where needed)
    raw_doc = yaml.safe_load(PARAMS.read_text())
    for key, val in raw_doc[node]['ros__parameters'].items():
        assert values[key] == val
    assert set(values) == names


def test_spec_lists_have_unique_names_and_descriptions():
    for node, specs in NODE_SPECS.items():
        names = [s.name for s in specs]
        assert len(names) == len(set(names)), node
        assert all(s.description for s in specs)
        assert all(s.source in ('paper', 'ours') for s in specs)


# Paper Tables I-V, typed by hand from NOTES.md.
PAPER_VALUES = {
    'dt_s': 0.09, 'mass_kg': 0.480, 'inertia_kgm2': 0.00594, 'half_length_l_m': 0.075,
    'half_gauge_b_m': 0.055, 'lqr_q': [100.0, 100.0], 'lqr_r': 1.0,
    'observer_q': [1.0, 100.0, 1.0],
    'observer_r': 1.0, 'goal': [7.0, 4.0], 'c_s': 0.06, 'l_s': 0.3, 'obstacle_c_r': 0.0001,
    'obstacle_l_r': 0.5, 'hazard_c_r': 0.3, 'hazard_l_r': 0.6, 'sigmoid_gamma': 2.5,
    'sigmoid_z_bar': 0.4, 'hazard_initial': [100.0, 100.0], 'threshold_on_mps2': 0.4,
    'range_noise_std_m': 0.01, 'bearing_noise_std_rad': math.pi / 180.0,
    'system_noise_var': [1e-4, 1e-4, (math.pi / 180.0) ** 2],
    'observation_noise_var': [1e-4, (math.pi / 180.0) ** 2],
}


def test_paper_sourced_values_match_the_tables():
    values = resolve_all(PARAMS, None)
    seen = set()
    for node, specs in NODE_SPECS.items():
        for s in specs:
            if s.source != 'paper':
                continue
            assert s.name in PAPER_VALUES, f'{node}.{s.name} marked paper but not in the tables'
            paper = pytest.approx(PAPER_VALUES[s.name], rel=1e-12)
            assert s.default == paper, f'{node}.{s.name} default'
            assert values[node][s.name] == paper, f'{node}.{s.name}'
            seen.add(s.name)
    assert seen == set(PAPER_VALUES)


def test_params_file_builds_every_core():
    v = resolve_all(PARAMS, SCENARIO)
    sim = build_sim(sim_settings.apply_scenario(v['simulator'])[0])
    sensor = build_sensor(sim_settings.apply_scenario(v['range_bearing_sensor'])[0])
    obs = build_observer(v['dac_observer'])
    ctl = build_controller(v['di_controller'])
    g = build_guidance(v['potential_guidance'])
    # R_x0 of the built field = hand value 0.0832768 N (see test_terrain_dynamics)
    assert sim.dynamics.field.nominal_resistance_n == pytest.approx(
        0.07776 + 26.873856 / 52000 + 0.005)
    assert sim.start == (1.0, 3.0, 0.0, 0.0, 0.0)
    assert len(sensor.landmarks) == 8
    assert obs.translational.input_gain == pytest.approx(1 / 0.48)
    assert obs.rotational.input_gain == pytest.approx(-1 / 0.00594)
    assert ctl.config.max_track_thrust_n == 0.6
    assert g.config.mode is AvoidanceMode.REGION
    assert (g.config.goal_x_m, g.config.goal_y_m) == (7.0, 4.0)


# --------------------------------------------------------------- scenario file --------

def test_scenario_file_loads_with_hand_values():
    sc = load_scenario(SCENARIO)
    assert sc.name == 'paper' and sc.seed == 1
    assert sc.start == (1.0, 3.0, 0.0) and sc.goal == (7.0, 4.0)
    assert len(sc.rough_regions) == 1 and len(sc.landmarks) == 8
    r = sc.rough_regions[0]
    assert (r.radius_m, r.strength_c_c, r.sharpness_l_c) == (0.5, 1.5, 40.0)
    # NOTES: the centre lies on the straight start-goal path: y = 3 + (x - 1)/6 -> 3.19167 at 2.15
    assert r.y_m == pytest.approx(3.0 + (r.x_m - 1.0) / 6.0, abs=1e-3)
    assert 1.0 < r.x_m < 7.0
    # no landmark inside the rough disc or on the start/goal
    for lx, ly in sc.landmarks:
        assert math.hypot(lx - r.x_m, ly - r.y_m) > r.radius_m
        assert math.hypot(lx - 7.0, ly - 4.0) > 0.5 and math.hypot(lx - 1.0, ly - 3.0) > 0.5
    assert sc.regions_flat == [r.x_m, r.y_m, 0.5, 1.5, 40.0]
    assert sc.landmarks_flat[:4] == [1.6, 1.9, 2.6, 4.6]


def test_params_and_scenario_describe_the_same_world():
    params = load_params_file(PARAMS)
    sc = load_scenario(SCENARIO)
    assert params['simulator']['rough_regions'] == pytest.approx(sc.regions_flat)
    assert params['range_bearing_sensor']['landmarks'] == pytest.approx(sc.landmarks_flat)
    assert params['simulator']['start_pose'] == pytest.approx(list(sc.start))
    assert params['ekf_slam']['initial_pose'] == pytest.approx(list(sc.start))
    assert params['potential_guidance']['goal'] == pytest.approx(list(sc.goal))


def test_scenario_overrides_node_values(tmp_path):
    doc = yaml.safe_load(SCENARIO.read_text())
    doc['scenario'].update(seed=7, start=[0.5, 2.0, 0.3], goal=[6.0, 1.0], duration_s=12.0,
                           landmarks=[[1.0, 1.0]])
    p = tmp_path / 'sc.yaml'
    p.write_text(yaml.safe_dump(doc))
    v = resolve_all(PARAMS, p)
    sim_v, sc = sim_settings.apply_scenario(v['simulator'])
    assert sc is not None and sim_v['seed'] == 7 and sim_v['start_pose'] == [0.5, 2.0, 0.3]
    assert sim_v['duration_s'] == 12.0
    assert sim_settings.apply_scenario(v['range_bearing_sensor'])[0]['landmarks'] == [1.0, 1.0]
    from rover_guidance import settings as gs
    from rover_slam import settings as ss
    assert gs.apply_scenario(v['potential_guidance'])['goal'] == [6.0, 1.0]
    assert ss.apply_scenario(v['ekf_slam'])['initial_pose'] == [0.5, 2.0, 0.3]


def test_scenario_two_element_start_gets_zero_heading():
    sc = scenario_from_mapping({'start': [1.0, 2.0], 'goal': [3.0, 4.0], 'rough_regions': [],
                                'landmarks': [[0.0, 0.0]]})
    assert sc.start == (1.0, 2.0, 0.0)


# ------------------------------------------------------------------- bad values -------

def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_nan_parameter_is_rejected_with_its_name(tmp_path):
    text = PARAMS.read_text().replace('mass_kg: 0.480                   # paper Table I\n'
                                      '    inertia_kgm2: 0.00594            # paper Table I\n'
                                      '    half_length_l_m',
                                      'mass_kg: .nan\n    inertia_kgm2: 0.00594\n'
                                      '    half_length_l_m', 1)
    assert '.nan' in text
    p = _write(tmp_path, 'p.yaml', text)
    with pytest.raises(ParamError, match='mass_kg'):
        resolve_all(p, None)
    with pytest.raises(ParamError, match=r'lqr_q.*finite'):
        resolve(CONTROLLER_SPECS, {'lqr_q': [100.0, float('nan')]})


@pytest.mark.parametrize('node, builder, specs, error', [
    ('simulator', build_sim, SIM_SPECS, DynamicsError),
    ('di_controller', build_controller, CONTROLLER_SPECS, ControlError),
    ('dac_observer', build_observer, OBSERVER_SPECS, ObserverError),
])
def test_negative_mass_is_rejected_with_its_name(node, builder, specs, error):
    values = resolve(specs, {'mass_kg': -0.48})
    with pytest.raises(error, match='mass_kg'):
        builder(values)


@pytest.mark.parametrize('override, error, name', [
    ({'gravity_mps2': 0.0}, TerrainError, 'gravity_mps2'),
    ({'rough_regions': [2.0, 3.0, 0.5]}, SettingsError, 'rough_regions'),
    ({'rough_regions': [2.0, 3.0, -0.5, 1.5, 40.0]}, TerrainError, 'radius_m'),
    ({'clock_mode': 'fast'}, SettingsError, 'clock_mode'),
    ({'start_pose': [1.0, 2.0]}, SettingsError, 'start_pose'),
    ({'slip_rough': 1.5}, DynamicsError, 'slip_rough'),
])
def test_bad_simulator_values(override, error, name):
    with pytest.raises(error, match=name):
        build_sim(resolve(SIM_SPECS, override))


def test_bad_sensor_guidance_values():
    with pytest.raises(SensorError, match='landmark'):
        build_sensor(resolve(SENSOR_SPECS, {'landmarks': []}))
    with pytest.raises(SettingsError, match='landmarks'):
        build_sensor(resolve(SENSOR_SPECS, {'landmarks': [1.0, 2.0, 3.0]}))
    with pytest.raises(GuidanceError, match='bogus'):
        build_guidance(resolve(GUIDANCE_SPECS, {'avoidance_mode': 'bogus'}))
    with pytest.raises(ObserverError, match='observer_q'):
        build_observer(resolve(OBSERVER_SPECS, {'observer_q': [1.0, 2.0]}))


def test_wrong_types_are_rejected_with_the_name():
    with pytest.raises(ParamError, match='samples_on.*integer'):
        resolve(OBSERVER_SPECS, {'samples_on': 2.5})
    with pytest.raises(ParamError, match='reverse_while_detected.*bool'):
        resolve(GUIDANCE_SPECS, {'reverse_while_detected': 1})
    with pytest.raises(ParamError, match='mass_kg.*number'):
        resolve(SIM_SPECS, {'mass_kg': 'heavy'})
    with pytest.raises(ParamError, match='goal.*list'):
        resolve(GUIDANCE_SPECS, {'goal': 7.0})
    with pytest.raises(ParamError, match='avoidance_mode.*string'):
        resolve(GUIDANCE_SPECS, {'avoidance_mode': 3})
    # ints are accepted for floats and converted
    assert resolve(SIM_SPECS, {'mass_kg': 1})['mass_kg'] == 1.0
    assert isinstance(resolve(SIM_SPECS, {'mass_kg': 1})['mass_kg'], float)


def test_unknown_keys_are_rejected_with_the_name(tmp_path):
    with pytest.raises(ParamError, match='mass_kgg'):
        resolve(SIM_SPECS, {'mass_kgg': 0.48})
    assert 'mass_kgg' not in resolve(SIM_SPECS, {'mass_kgg': 0.48}, strict=False)
    text = PARAMS.read_text().replace('    max_track_thrust_n: 0.6',
                                      '    max_track_thrust_n: 0.6\n    max_thrust: 0.7')
    p = _write(tmp_path, 'p.yaml', text)
    with pytest.raises(ParamError, match='max_thrust'):
        resolve_all(p, None)
    with pytest.raises(RunError, match='controler'):
        resolve_all(PARAMS, None, {'controler': {'lqr_r': 2.0}})
    with pytest.raises(ScenarioError, match='gaol'):
        scenario_from_mapping({'gaol': [7.0, 4.0], 'landmarks': [[0.0, 0.0]]})


def test_missing_and_invalid_files(tmp_path):
    missing = tmp_path / 'nope.yaml'
    with pytest.raises(ParamError, match='nope.yaml'):
        load_params_file(missing)
    with pytest.raises(ScenarioError, match='nope.yaml'):
        load_scenario(missing)
    bad = _write(tmp_path, 'bad.yaml', 'simulator:\n  ros__parameters: {mass_kg: [0.48\n')
    with pytest.raises(ParamError, match=r'bad.yaml.*not valid YAML'):
        load_params_file(bad)
    with pytest.raises(ScenarioError, match=r'bad.yaml.*not valid YAML'):
        load_scenario(bad)
    no_ros = _write(tmp_path, 'nr.yaml', 'simulator:\n  mass_kg: 0.48\n')
    with pytest.raises(ParamError, match='ros__parameters'):
        load_params_file(no_ros)
    no_top = _write(tmp_path, 'nt.yaml', 'name: paper\n')
    with pytest.raises(ScenarioError, match='scenario'):
        load_scenario(no_top)
    # a missing scenario file named by the run raises when the run starts
    v = resolve_all(PARAMS, missing)
    with pytest.raises(ScenarioError, match='nope.yaml'):
        headless.run(v, max_steps=1)


@pytest.mark.parametrize('patch, name', [
    ({'landmarks': []}, 'landmark'),
    ({'duration_s': -1.0}, 'duration_s'),
    ({'seed': -3}, 'seed'),
    ({'goal': [7.0, float('nan')]}, 'goal'),
    ({'goal': [7.0]}, 'goal'),
    ({'landmarks': [[1.0, 2.0, 3.0]]}, 'landmark'),
    ({'rough_regions': [{'x_m': 2.0, 'y_m': 3.0, 'radius_m': 0.0}]}, 'radius'),
    ({'rough_regions': [{'x_m': 2.0, 'y_m': 3.0, 'colour': 1.0}]}, 'rough_regions'),
])
def test_bad_scenario_values(tmp_path, patch, name):
    doc = yaml.safe_load(SCENARIO.read_text())
    doc['scenario'].update(patch)
    p = tmp_path / 'sc.yaml'
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError, match=name) as info:
        load_scenario(p)
    assert 'sc.yaml' in str(info.value)


def test_headless_main_reports_config_errors(capsys, tmp_path):
    rc = headless.main(['--params', str(PARAMS), '--scenario', str(SCENARIO),
                        '--set', 'di_controller.mass_kg=-1.0'])
    assert rc == 2
    assert 'mass_kg' in capsys.readouterr().err
    with pytest.raises(RunError, match='node.param=value'):
        parse_overrides(['lqr_r=2'])
    assert parse_overrides(['potential_guidance.avoidance_mode=paper',
                            'di_controller.lqr_q=[1, 2]']) == {
        'potential_guidance': {'avoidance_mode': 'paper'}, 'di_controller': {'lqr_q': [1, 2]}}


def test_param_spec_with_unsupported_default():
    with pytest.raises(ParamError, match='weird'):
        resolve([ParamSpec(name='weird', default=None, description='x')], {'weird': 1})


# ------------------------------------------------------------------------ codec -------

def test_codec_quaternion_hand_values_and_round_trip():
    assert codec.yaw_to_quaternion(math.pi / 2) == pytest.approx(
        (0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)))
    assert codec.yaw_to_quaternion(0.0) == (0.0, 0.0, 0.0, 1.0)
    assert codec.quaternion_to_yaw(0.0, 0.0, 1.0, 0.0) == pytest.approx(math.pi)
    for yaw in (-3.1, -1.0, 0.0, 0.5, 2.9, math.pi):
        assert codec.yaw_through_quaternion(yaw) == pytest.approx(yaw, abs=1e-12)
    # 2 pi + 0.3 comes back wrapped
    assert codec.yaw_through_quaternion(2 * math.pi + 0.3) == pytest.approx(0.3, abs=1e-12)


def test_codec_wrench_sign_and_exact_inverse():
    # M_c = b (F1 - F2) > 0 turns toward negative yaw (eq. 2) -> torque.z (CCW) must be negative
    fx, tz = codec.thrust_to_wrench(0.2, 0.004)
    assert fx == 0.2 and tz == -0.004
    for u, m in ((0.1, -0.003), (-0.33, 0.0123456789), (0.0, 0.0)):
        assert codec.wrench_to_thrust(*codec.thrust_to_wrench(u, m)) == (u, m)


def test_codec_range_bearing_and_stamps():
    x, y = codec.range_bearing_to_point(2.0, math.pi / 6)
    assert (x, y) == pytest.approx((math.sqrt(3.0), 1.0))
    r, b = codec.range_bearing_through_point(1.5, -2.0)
    assert r == pytest.approx(1.5, abs=1e-15) and b == pytest.approx(-2.0, abs=1e-15)
    # integer nanoseconds: 0.09 s = 90 000 000 ns, no float drift after many steps
    assert codec.step_time_ns(3, 0.09) == 270_000_000
    assert codec.step_time_ns(100_000, 0.09) == 9_000_000_000_000
    assert codec.ns_to_stamp(codec.step_time_ns(12, 0.09)) == (1, 80_000_000)
    assert codec.stamp_to_ns(*codec.ns_to_stamp(123_456_789_012)) == 123_456_789_012


# ------------------------------------------- regressions of bugs found while testing ----

@pytest.mark.parametrize('patch, name', [
    ({'start': 5}, 'start'),
    ({'landmarks': 5}, 'landmark'),
    ({'duration_s': 'long'}, 'duration_s'),
    ({'duration_s': [400.0]}, 'duration_s'),
])
def test_malformed_scenario_types_raise_scenario_error(tmp_path, patch, name):
    doc = yaml.safe_load(SCENARIO.read_text())
    doc['scenario'].update(patch)
    p = tmp_path / 'sc.yaml'
    p.write_text(yaml.safe_dump(doc))
    try:
        load_scenario(p)
    except ScenarioError as exc:
        assert name in str(exc) and 'sc.yaml' in str(exc)
        return
    raise AssertionError('no error raised')


def test_quaternion_to_yaw_range_is_half_open():
    assert codec.yaw_through_quaternion(-math.pi) == pytest.approx(math.pi)


def test_a_double_array_from_the_parameter_service_is_a_list() -> None:
    """``ros2 param set`` hands a double array over as array.array('d'); it is accepted."""
    import array

    from rover_common.params import resolve
    from rover_control.settings import CONTROLLER_SPECS
    values = resolve(CONTROLLER_SPECS, {'lqr_q': array.array('d', [4.0, 5.0])})
    assert values['lqr_q'] == [4.0, 5.0]
