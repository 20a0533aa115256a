"""DAC observers (eqs. 29-31) and the rough-terrain detector with hysteresis."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from rover_observer.dac import (DacObserver, ObserverError, RoughTerrainDetector, dac_matrices,
                                observer_gain_dual_lqr, rotational_observer,
                                translational_observer)
from rover_observer.settings import default_values, detector_config

DT = 0.09
Q = (1.0, 100.0, 1.0)   # Table IV
R = 1.0


def _riccati_by_iteration(a, c, q, r, iters=200000, tol=1e-14):
    """Filter Riccati recursion P <- A P A' - A P C' (C P C' + R)^-1 C P A' + Q, to convergence."""
    c = c.reshape(1, -1)
    p = q.copy()
    for _ in range(iters):
        s = (c @ p @ c.T).item() + r
        k = a @ p @ c.T / s
        p_new = a @ p @ a.T - s * (k @ k.T) + q
        if np.max(np.abs(p_new - p)) < tol * max(1.0, np.max(np.abs(p))):
            return p_new
        p = p_new
    raise AssertionError('Riccati recursion did not converge')


def test_dac_matrices_hand_values():
    a, b, c = dac_matrices(0.1)
    np.testing.assert_allclose(a, [[1, 0.1, 0.005], [0, 1, 0.1], [0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(b, [0.1, 0, 0])
    np.testing.assert_allclose(c, [1, 0, 0])
    # A is the exact transition of (v, z1, z2) with z1' = z2, z2' = 0, v' = z1: expm of the
    # continuous generator
    import scipy.linalg
    f = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    np.testing.assert_allclose(a, scipy.linalg.expm(f * 0.1), atol=1e-15)
    with pytest.raises(ObserverError, match='dt_s'):
        dac_matrices(0.0)


def test_observer_gain_stable_satisfies_dare_and_matches_iteration():
    a, _, c = dac_matrices(DT)
    gain = observer_gain_dual_lqr(a, c, Q, R)
    assert gain.shape == (3,)
    # closed-loop estimation error matrix A - L C is Schur stable
    acl = a - np.outer(gain, c)
    rho = max(abs(np.linalg.eigvals(acl)))
    assert rho < 1.0
    # independent: iterate the Riccati recursion ourselves
    qm = np.diag(Q)
    p = _riccati_by_iteration(a, c, qm, R)
    c2 = c.reshape(1, 3)
    s = (c2 @ p @ c2.T).item() + R
    # DARE residual of our P
    resid = a @ p @ a.T - a @ p @ c2.T @ c2 @ p @ a.T / s + qm - p
    assert np.max(np.abs(resid)) < 1e-8 * np.max(np.abs(p))
    l_ref = (a @ p @ c2.T / s).reshape(3)
    np.testing.assert_allclose(gain, l_ref, rtol=1e-7)
    # gain is the steady-state Kalman predictor gain: L = A K_f with K_f = P C'/(C P C' + R)
    # and the error covariance it produces, P = (A - L C) P (A - L C)' + Q + L R L', is P itself
    lyap = acl @ p @ acl.T + qm + R * np.outer(gain, gain)
    np.testing.assert_allclose(lyap, p, rtol=1e-7, atol=1e-9)


def test_observer_gain_rejects_bad_weights():
    a, _, c = dac_matrices(DT)
    with pytest.raises(ObserverError, match='Q'):
        observer_gain_dual_lqr(a, c, (1.0, -1.0, 1.0), R)
    with pytest.raises(ObserverError, match='R'):
        observer_gain_dual_lqr(a, c, Q, 0.0)
    with pytest.raises(ObserverError, match='mass_kg'):
        translational_observer(dt_s=DT, mass_kg=0.0, q_diag=Q, r=R)
    with pytest.raises(ObserverError, match='inertia_kgm2'):
        rotational_observer(dt_s=DT, inertia_kgm2=-1.0, q_diag=Q, r=R)


def _simulate_plant(*, n, gain_in, c1, c2, u_of_k, v0=0.02):
    """Plant v' = gain_in * u(t) + z(t), z = c1 t + c2, u piecewise constant on [t_k, t_k+1).

    Exact solution: v(t_k) = v0 + gain_in * sum_{j<k} u_j dT + c2 t_k + c1 t_k^2 / 2 (no A used).
    """
    u = np.array([u_of_k(k) for k in range(n)])
    t = DT * np.arange(n + 1)
    v = v0 + gain_in * DT * np.concatenate([[0.0], np.cumsum(u)]) + c2 * t + 0.5 * c1 * t * t
    return u, v, t


@pytest.mark.parametrize('c1, c2', [(0.02, -0.17), (-0.05, 0.3), (0.0, -0.5)])
def test_translational_observer_tracks_ramp_disturbance(c1, c2):
    m = 0.48
    obs = translational_observer(dt_s=DT, mass_kg=m, q_diag=Q, r=R)
    n = 3000
    u, v, t = _simulate_plant(n=n, gain_in=1.0 / m, c1=c1, c2=c2,
                              u_of_k=lambda k: 0.1 + 0.05 * math.sin(0.3 * k))
    errs = []
    for k in range(n):
        est = obs.step(u=float(u[k]), y=float(v[k]))   # -> estimate at t_{k+1}
        z_true = c1 * t[k + 1] + c2
        errs.append((est.rate - v[k + 1], est.z1 - z_true, est.z2 - c1))
    errs = np.abs(np.array(errs))
    # Initial error is O(|c2|). A - L C has a fast complex pair (|lambda| = 0.436) and a slow
    # real pole (0.991, time constant ~10 s, set by Q = diag[1 100 1]); after 2500 steps
    # (0.991^2500 ~ 1e-10) the error is gone to numerical precision.
    assert np.all(errs[2500:] < 1e-6)
    assert errs[0:5, 1].max() > 1e-3 or abs(c2) < 1e-3   # there really was a transient
    # z2 converges to the ramp slope c1 (eq. 29: z1' = z2, z2' = 0)
    assert obs.estimate.z2 == pytest.approx(c1, abs=1e-7)


def test_observer_error_decays_at_spectral_radius():
    a, _, c = dac_matrices(DT)
    rho = max(abs(np.linalg.eigvals(a - np.outer(observer_gain_dual_lqr(a, c, Q, R), c))))
    obs = translational_observer(dt_s=DT, mass_kg=0.48, q_diag=Q, r=R)
    _, v, t = _simulate_plant(n=1200, gain_in=1 / 0.48, c1=0.0, c2=-0.2, u_of_k=lambda k: 0.0)
    e = []
    for k in range(1200):
        est = obs.step(u=0.0, y=float(v[k]))
        e.append(abs(est.z1 + 0.2))
    # after the fast pair has died out the error decays exactly like the dominant real pole
    assert e[1100] / e[600] == pytest.approx(rho ** 500, rel=1e-3)
    # and 90 % of a step disturbance is picked up within 3 s (fast pair dominates the z1 channel)
    assert e[34] < 0.1 * 0.2


def test_rotational_observer_input_sign():
    """Eq. (31) with (17): psi'' = z_r - M_c / J. With the -1/J sign the observer sees z_r only."""
    j = 0.00594
    obs = rotational_observer(dt_s=DT, inertia_kgm2=j, q_diag=Q, r=R)
    assert obs.input_gain == pytest.approx(-1.0 / j)
    m_c, z_r = 0.002, 0.15                    # M_c/J = 0.3367 rad/s^2, clearly != z_r
    _, w, _ = _simulate_plant(n=3000, gain_in=-1.0 / j, c1=0.0, c2=z_r, u_of_k=lambda k: m_c,
                              v0=0.0)
    for k in range(3000):
        est = obs.step(u=m_c, y=float(w[k]))
    assert est.z1 == pytest.approx(z_r, abs=1e-6)
    # the wrong sign (+1/J) would converge to z_r - 2 M_c/J instead
    wrong = DacObserver(dt_s=DT, input_gain=+1.0 / j, q_diag=Q, r=R)
    for k in range(3000):
        bad = wrong.step(u=m_c, y=float(w[k]))
    assert bad.z1 == pytest.approx(z_r - 2 * m_c / j, abs=1e-5)


def test_translational_observer_recovers_plant_disturbance_from_eq_12():
    """z_t1 of eq. (12) with the 1/m: constant R_x, slip a -> z = (-R_x - a U)/m."""
    m, r_x, a, u_c = 0.48, 0.0833, 0.05, 0.12
    z = (-r_x - a * u_c) / m                  # = -0.18604 m/s^2
    obs = translational_observer(dt_s=DT, mass_kg=m, q_diag=Q, r=R)
    _, v, _ = _simulate_plant(n=3000, gain_in=1 / m, c1=0.0, c2=z, u_of_k=lambda k: u_c, v0=0.01)
    for k in range(3000):
        est = obs.step(u=u_c, y=float(v[k]))
    assert est.z1 == pytest.approx(-0.186042, abs=1e-5)


def test_observer_rejects_nonfinite_and_bad_init():
    obs = translational_observer(dt_s=DT, mass_kg=0.48, q_diag=Q, r=R)
    with pytest.raises(ObserverError):
        obs.step(u=float('nan'), y=0.0)
    with pytest.raises(ObserverError, match='initial_state'):
        DacObserver(dt_s=DT, input_gain=1.0, initial_state=(0.0, 0.0), q_diag=Q, r=R)
    with pytest.raises(ObserverError, match='input_gain'):
        DacObserver(dt_s=DT, input_gain=0.0, q_diag=Q, r=R)


# ============================== detector ==============================================

def _detector_config(**changes):
    """Return the default detector (OBSERVER_SPECS) with ``changes``."""
    return dataclasses.replace(detector_config(default_values()), **changes)


def _det(**kw):
    return RoughTerrainDetector(config=_detector_config(**kw))


def test_detector_needs_samples_on_consecutive_samples():
    d = _det(threshold_on_mps2=0.4, threshold_off_mps2=0.35, samples_on=2, samples_off=5)
    # isolated spikes above 0.4 separated by low samples never raise
    flags = [d.update(v) for v in [0.3, 0.45, 0.3, 0.5, 0.1, 0.41, 0.39, 0.6, 0.0] * 20]
    assert not any(flags) and d.onsets == 0
    # two in a row raise on the second; the threshold itself counts (>=); magnitude is used
    assert d.update(0.4) is False
    assert d.update(-0.5) is True
    assert d.onsets == 1


def test_detector_samples_off_and_band_without_chatter():
    d = _det(threshold_on_mps2=0.4, threshold_off_mps2=0.35, samples_on=2, samples_off=5)
    d.update(0.6)
    d.update(0.6)
    assert d.active
    rng = np.random.default_rng(5)
    # noise inside the hysteresis band (0.35, 0.4): the state never changes, either way
    band = rng.uniform(0.351, 0.399, size=2000)
    assert all(d.update(v) for v in band)
    # four samples below the release threshold are not enough, a fifth is
    for _ in range(4):
        assert d.update(0.2) is True
    assert d.update(0.36) is True          # the run of "below" is broken -> counter reset
    for _ in range(4):
        assert d.update(0.2) is True
    assert d.update(0.2) is False
    # and once released, the same band noise never raises it again
    assert not any(d.update(v) for v in band)
    assert d.onsets == 1


def test_detector_onsets_bounded_for_noise_across_both_thresholds():
    """Each onset needs samples_on samples >= on, each release samples_off samples < off."""
    rng = np.random.default_rng(11)
    sig = 0.375 + 0.05 * rng.standard_normal(5000)
    d = _det(threshold_on_mps2=0.4, threshold_off_mps2=0.35, samples_on=2, samples_off=5)
    flags = np.array([d.update(float(v)) for v in sig])
    below = np.abs(sig) < 0.35

    # number of disjoint windows of 5 consecutive "below" samples bounds the releases
    releases_possible, run = 0, 0
    for b in below:
        run = run + 1 if b else 0
        if run == 5:
            releases_possible += 1
            run = 0
    naive_crossings = int(np.sum(np.diff((np.abs(sig) >= 0.4).astype(int)) == 1))
    assert d.onsets <= releases_possible + 1
    assert d.onsets == int(np.sum(np.diff(np.concatenate([[0], flags.astype(int)])) == 1))
    assert d.onsets < naive_crossings / 10       # far fewer onsets than raw threshold crossings
    # every rising edge of the flag is preceded by 2 samples >= 0.4, every falling edge by 5 < 0.35
    f = flags.astype(int)
    for k in np.nonzero(np.diff(f) == 1)[0] + 1:
        assert np.all(np.abs(sig[k - 1:k + 1]) >= 0.4)
    for k in np.nonzero(np.diff(f) == -1)[0] + 1:
        assert np.all(np.abs(sig[k - 4:k + 1]) < 0.35)


def test_detector_config_validation():
    with pytest.raises(ObserverError, match='threshold_off_mps2'):
        _detector_config(threshold_on_mps2=0.3, threshold_off_mps2=0.35)
    with pytest.raises(ObserverError, match='samples_on'):
        _detector_config(samples_on=0)
    with pytest.raises(ObserverError, match='threshold_on_mps2'):
        _detector_config(threshold_on_mps2=float('nan'))
    with pytest.raises(ObserverError, match='z_t1_hat'):
        _det().update(float('inf'))
