"""rover_common.stats gives scipy.stats' chi-square and binomial numbers without importing it.

The NEES band (metrics.nees_band) and the calibration band (metrics.calibration_band) used
``scipy.stats``; rover_common.stats replaces it. Checked here: the incomplete gamma functions
and chi-square CDF, survival function and quantile against scipy over a grid of degrees of
freedom and probabilities (1e-9 relative), the quantile against closed forms (2 dof) and
against 60-digit decimal roots of the even-dof closed form (correctly rounded), the
binomial CDF and quantile against scipy (quantiles equal), and both bands as metrics
computes them against the same formulas through scipy.
"""
from __future__ import annotations

import math
from decimal import Decimal, localcontext

import pytest
from scipy import special
from scipy.stats import binom, chi2

from rover_bringup import metrics
from rover_common import stats

REL = 1e-9
DOFS = (1, 2, 3, 4, 5, 6, 9, 10, 15, 30, 60, 99, 150, 300, 600, 1500, 3600, 0.5, 2.5, 7.3)
PROBS = (1e-12, 1e-6, 1e-3, 0.01, 0.025, (1 - 0.95) / 2, 0.05, 0.1, 0.25, 0.5, 0.6, 0.75,
         0.9, 0.95, 0.975, 0.99, 0.999, 1 - 1e-6, 1 - 1e-10)


@pytest.mark.parametrize('dof', DOFS)
def test_chi2_quantile_matches_scipy(dof: float) -> None:
    for p in PROBS:
        x = stats.chi2_ppf(p, dof)
        assert x == pytest.approx(float(chi2.ppf(p, dof)), rel=REL), (dof, p)
        # and it is the root: the CDF (or, above the median, the survival function) at x
        if p <= 0.5:
            assert stats.chi2_cdf(x, dof) == pytest.approx(p, rel=REL), (dof, p)
        else:
            assert stats.chi2_sf(x, dof) == pytest.approx(1.0 - p, rel=REL), (dof, p)


@pytest.mark.parametrize('a', (0.25, 0.5, 1.0, 1.5, 3.0, 10.0, 50.0, 300.0, 3000.0))
def test_incomplete_gamma_matches_scipy(a: float) -> None:
    for x in (1e-6, 1e-3, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 50.0, 100.0, 300.0, 350.0, 3000.0,
              3200.0):
        for mine, ref in ((stats.gamma_p(a, x), float(special.gammainc(a, x))),
                          (stats.gamma_q(a, x), float(special.gammaincc(a, x)))):
            if ref > 1e-250:  # below, both underflow their own way
                assert mine == pytest.approx(ref, rel=REL), (a, x)
        assert stats.chi2_cdf(2.0 * x, 2.0 * a) == pytest.approx(
            float(chi2.cdf(2.0 * x, 2.0 * a)), rel=REL, abs=1e-250)


def test_chi2_closed_forms_and_edges() -> None:
    # 2 dof: the CDF is 1 - exp(-x / 2), the quantile -2 log(1 - p)
    for p in (1e-9, 0.025, 0.5, 0.95, 0.975, 1 - 1e-9):
        assert stats.chi2_ppf(p, 2) == pytest.approx(-2.0 * math.log1p(-p), rel=1e-14)
    assert stats.chi2_cdf(3.0, 2) == pytest.approx(1.0 - math.exp(-1.5), rel=1e-15)
    assert stats.chi2_ppf(0.0, 3) == 0.0 and stats.chi2_ppf(1.0, 3) == math.inf
    assert stats.chi2_cdf(0.0, 3) == 0.0 and stats.chi2_sf(-1.0, 3) == 1.0
    assert stats.gamma_p(2.0, math.inf) == 1.0 and stats.gamma_q(2.0, 0.0) == 1.0
    for bad in ((0.5, 0), (1.5, 3), (math.nan, 3), (0.5, -1), (0.5, math.inf)):
        with pytest.raises(ValueError):
            stats.chi2_ppf(*bad)


def _even_dof_root(p: float, dof: int) -> float:
    """Return the chi2(dof) quantile of p (even dof) from its closed-form CDF, 60 digits."""
    with localcontext() as ctx:
        ctx.prec = 60
        k = dof // 2

        def cdf(x: Decimal) -> Decimal:
            y = x / 2
            term, total = Decimal(1), Decimal(1)
            for j in range(1, k):
                term = term * y / j
                total += term
            return 1 - (-y).exp() * total

        lo, hi, target = Decimal(0), Decimal(10 * dof + 100), Decimal(p)
        for _ in range(230):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if cdf(mid) < target else (lo, mid)
        return float(lo)


@pytest.mark.parametrize('dof', (2, 6, 30, 60))
def test_chi2_quantile_is_correctly_rounded(dof: int) -> None:
    for p in (1e-10, (1 - 0.95) / 2, 0.5, 0.95, 1 - (1 - 0.95) / 2, 1 - 1e-9):
        assert stats.chi2_ppf(p, dof) == _even_dof_root(p, dof), (dof, p)


@pytest.mark.parametrize('n', (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2400))
def test_binomial_cdf_and_quantile_match_scipy(n: int) -> None:
    for p in (0.01, 0.1, 0.5, 0.9, 0.95, 0.99):
        for q in (0.0, 0.001, 0.025, (1 - 0.95) / 2, 0.05, 0.5, 0.95, 0.975, 0.999, 1.0):
            assert stats.binom_ppf(q, n, p) == binom.ppf(q, n, p), (n, p, q)
        for k in (0, 1, n // 4, n // 2, n - 1, n):
            ref = float(binom.cdf(k, n, p))
            assert stats.binom_cdf(k, n, p) == pytest.approx(ref, rel=REL, abs=1e-300)
    assert stats.binom_cdf(-1, n, 0.5) == 0.0
    with pytest.raises(ValueError):
        stats.binom_ppf(0.5, n, 1.5)


def test_the_bands_are_scipys() -> None:
    # metrics' two bands, as they were computed with scipy.stats
    for samples in (1, 2, 5, 10, 24, 100, 200, 300, 1200):
        lo = (1.0 - 0.95) / 2.0
        ref = (float(chi2.ppf(lo, 3 * samples)) / samples,
               float(chi2.ppf(1.0 - lo, 3 * samples)) / samples)
        assert metrics.nees_band(3, samples) == pytest.approx(ref, rel=1e-14), samples
    for runs in (1, 2, 5, 10, 24, 100, 200, 300, 1200):
        ref = (float(binom.ppf(0.025, runs, 0.95)) / runs,
               float(binom.ppf(0.975, runs, 0.95)) / runs)
        assert metrics.calibration_band(runs) == ref, runs


def test_the_run_path_does_not_import_scipy_stats() -> None:
    # the point of rover_common.stats: scipy.stats (seconds to import) is out of every run
    import ast
    for module in (stats, metrics):
        tree = ast.parse(open(module.__file__).read())  # type: ignore[arg-type]
        names = [alias.name for node in ast.walk(tree) if isinstance(node, ast.Import)
                 for alias in node.names]
        names += [node.module or '' for node in ast.walk(tree)
                  if isinstance(node, ast.ImportFrom)]
        assert not [n for n in names if n.startswith('scipy')], (module.__name__, names)
