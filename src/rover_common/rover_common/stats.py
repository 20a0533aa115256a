"""Chi-square and binomial quantiles for the run and campaign bands (pure: ``math`` only).

The NEES band of :func:`rover_bringup.metrics.nees_band` needs chi-square quantiles, and the
calibration band of :func:`rover_bringup.metrics.calibration_band` binomial ones. They used
``scipy.stats``, whose import costs about 1 s idle and 4-5 s on a loaded machine at the end
of every run; these few functions give the same numbers (test_stats compares them with
``scipy.stats`` over a grid).

* :func:`gamma_p` / :func:`gamma_q`: the regularized incomplete gamma functions
  ``P(a, x) = gamma(a, x) / Gamma(a)`` and ``Q = 1 - P``, by their power series
  (``x < a + 1``) or Legendre's continued fraction (Lentz's method), as in Numerical
  Recipes (3rd ed., section 6.2), each summed to the last bit of a float;
* :func:`chi2_cdf`, :func:`chi2_sf` and :func:`chi2_ppf`: chi-square with ``dof`` degrees of
  freedom is the gamma distribution of shape ``dof / 2`` and scale 2; the quantile solves
  ``P = p`` (or ``Q = 1 - p`` above the median) by Newton's method kept inside a bisection
  bracket, then (integer ``dof``) refined in 50-digit decimals to the correctly rounded
  float;
* :func:`binom_cdf` and :func:`binom_ppf`: the binomial CDF by summing its pmf (from
  ``math.lgamma``) with compensated summation, and its quantile, the smallest ``k`` with
  ``CDF(k) >= q`` (what ``scipy.stats.binom.ppf`` returns).
"""
from __future__ import annotations

import decimal
import math
from decimal import Decimal

__all__ = ['binom_cdf', 'binom_ppf', 'chi2_cdf', 'chi2_ppf', 'chi2_sf', 'gamma_p', 'gamma_q']

_EPS = 2.220446049250313e-16  # float epsilon
_TINY = 1e-300                # Lentz's guard against a zero denominator
_MAX_TERMS = 100_000          # series / continued-fraction terms: never reached for a < 1e9


def _log_prefix(a: float, x: float) -> float:
    """Return ``log(x**a * exp(-x) / Gamma(a))``, the factor both expansions share."""
    return a * math.log(x) - x - math.lgamma(a)


def _series(a: float, x: float) -> float:
    """``P(a, x)`` by its power series (converges fast for ``x < a + 1``)."""
    term = total = 1.0 / a
    ap = a
    for _ in range(_MAX_TERMS):
        ap += 1.0
        term *= x / ap
        total += term
        if abs(term) < abs(total) * _EPS:
            break
    return total * math.exp(_log_prefix(a, x))


def _continued_fraction(a: float, x: float) -> float:
    """``Q(a, x)`` by Legendre's continued fraction, modified Lentz (``x >= a + 1``)."""
    b = x + 1.0 - a
    c = 1.0 / _TINY
    d = 1.0 / b
    h = d
    for i in range(1, _MAX_TERMS):
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        d = _TINY if abs(d) < _TINY else d
        c = b + an / c
        c = _TINY if abs(c) < _TINY else c
        d = 1.0 / d
        step = d * c
        h *= step
        if abs(step - 1.0) < _EPS:
            break
    return h * math.exp(_log_prefix(a, x))


def _check_gamma(a: float, x: float) -> None:
    if not a > 0.0 or not math.isfinite(a):
        raise ValueError(f'gamma shape a must be finite and > 0, got {a!r}')
    if not x >= 0.0:
        raise ValueError(f'gamma argument x must be >= 0, got {x!r}')


def gamma_p(a: float, x: float) -> float:
    """Regularized lower incomplete gamma ``P(a, x)`` for ``a > 0``, ``x >= 0``."""
    _check_gamma(a, x)
    if x == 0.0:
        return 0.0
    if math.isinf(x):
        return 1.0
    return _series(a, x) if x < a + 1.0 else 1.0 - _continued_fraction(a, x)


def gamma_q(a: float, x: float) -> float:
    """Regularized upper incomplete gamma ``Q(a, x) = 1 - P(a, x)``, accurate when small."""
    _check_gamma(a, x)
    if x == 0.0:
        return 1.0
    if math.isinf(x):
        return 0.0
    return 1.0 - _series(a, x) if x < a + 1.0 else _continued_fraction(a, x)


def _check_dof(dof: float) -> None:
    if not dof > 0.0 or not math.isfinite(dof):
        raise ValueError(f'chi-square dof must be finite and > 0, got {dof!r}')


def chi2_cdf(x: float, dof: float) -> float:
    """Chi-square CDF with ``dof`` degrees of freedom: ``P(dof / 2, x / 2)`` (0 for x <= 0)."""
    _check_dof(dof)
    return 0.0 if x <= 0.0 else gamma_p(dof / 2.0, x / 2.0)


def chi2_sf(x: float, dof: float) -> float:
    """Chi-square survival function ``1 - CDF``: ``Q(dof / 2, x / 2)`` (1 for x <= 0)."""
    _check_dof(dof)
    return 1.0 if x <= 0.0 else gamma_q(dof / 2.0, x / 2.0)


def chi2_ppf(p: float, dof: float) -> float:
    """Chi-square quantile: the ``x`` with ``chi2_cdf(x, dof) == p`` (0 at p 0, inf at p 1).

    Solved on the gamma scale (``x = 2 y``, ``P(a, y) = p``, ``a = dof / 2``): below the
    median for ``P = p``, above it for ``Q = 1 - p`` (exact in floats for ``p >= 0.5``), so
    both tails keep their relative accuracy. Newton's steps (the derivative is the gamma
    density) stay inside a bracket that bisection shrinks when a step would leave it. For
    an integer ``dof`` up to 20 000 (every NEES band of a campaign of up to 6 666 runs) the
    root is then refined with 50-digit decimals (:func:`_refine`), so the result is ``x``
    correctly rounded: the float nearest the exact quantile of the float ``p``
    (``scipy.stats.chi2.ppf`` may be an ulp off).
    """
    _check_dof(dof)
    if not 0.0 <= p <= 1.0:
        raise ValueError(f'probability must be in [0, 1], got {p!r}')
    if p == 0.0:
        return 0.0
    if p == 1.0:
        return math.inf
    y = _gamma_quantile(p, dof / 2.0)
    if float(dof).is_integer() and dof <= _MAX_REFINED_DOF:
        return _refine(p, int(dof), y)
    return 2.0 * y


def _gamma_quantile(p: float, a: float) -> float:
    """Return the ``y`` with ``P(a, y) == p`` in floats (a few ulps), for ``0 < p < 1``."""
    upper = p > 0.5
    target = 1.0 - p if upper else p

    def f(y: float) -> float:  # increasing in y
        return target - gamma_q(a, y) if upper else gamma_p(a, y) - target

    lo, hi = 0.0, max(1.0, 2.0 * a)
    while f(hi) < 0.0:  # bracket the root: f(lo) < 0 <= f(hi)
        lo, hi = hi, 2.0 * hi
    y = _wilson_hilferty(p, a)
    y = y if lo < y < hi else 0.5 * (lo + hi)
    for _ in range(200):
        fy = f(y)
        if fy == 0.0:
            break
        if fy < 0.0:
            lo = y
        else:
            hi = y
        density = math.exp(_log_prefix(a, y)) / y
        step = fy / density if density > 0.0 else math.inf
        new = y - step
        if not lo < new < hi:  # a step out of the bracket: bisect instead
            new = 0.5 * (lo + hi)
        if abs(new - y) <= 2.0 * _EPS * new or hi - lo <= 2.0 * _EPS * hi:
            y = new
            break
        y = new
    return y


_DIGITS = 50               # decimal digits of :func:`_refine`
_MAX_REFINED_DOF = 20_000  # above (a campaign of 6 666 runs), the float root: the series grows


def _refine(p: float, dof: int, y0: float) -> float:
    """Return ``2 y`` correctly rounded, ``y`` the root of ``P(dof / 2, y) = p``, from ``y0``.

    Newton's method in :data:`_DIGITS`-digit decimals, from the float root (good to about
    1e-13, so two or three steps give 50 digits). ``P(a, y)`` is its power series, all
    terms positive, with ``Gamma(a)`` exact for a half-integer ``a``:
    ``Gamma(m) = (m - 1)!`` and ``Gamma(m + 1/2) = (2m)! sqrt(pi) / (4^m m!)``.
    """
    with decimal.localcontext() as ctx:
        ctx.prec = _DIGITS + 10
        a = Decimal(dof) / 2
        if dof % 2 == 0:
            gamma_a = Decimal(math.factorial(dof // 2 - 1))
        else:
            m = (dof - 1) // 2
            gamma_a = (Decimal(math.factorial(2 * m)) * _decimal_pi().sqrt()
                       / (Decimal(4) ** m * math.factorial(m)))
        target = Decimal(p)  # the float's exact value
        y = Decimal(y0)
        small = Decimal(10) ** -_DIGITS
        for _ in range(20):
            prefix = (a * y.ln() - y).exp() / gamma_a  # y^a e^-y / Gamma(a)
            term = total = 1 / a
            n = 0
            while term > total * small:
                n += 1
                term = term * y / (a + n)
                total += term
            step = (prefix * total - target) / (prefix / y)  # (P - p) / density
            y -= step
            if abs(step) <= y * small:
                break
        return float(2 * y)


def _decimal_pi() -> Decimal:
    """Pi to the current decimal precision (the ``decimal`` module's documented recipe)."""
    ctx = decimal.getcontext()
    ctx.prec += 2
    three = Decimal(3)
    last, t, total, n, na, d, da = Decimal(0), three, three, 1, 0, 0, 24
    while total != last:
        last = total
        n, na = n + na, na + 8
        d, da = d + da, da + 32
        t = (t * n) / d
        total += t
    ctx.prec -= 2
    return +total


def _wilson_hilferty(p: float, a: float) -> float:
    """Return a starting point: the Wilson-Hilferty cube-root normal approximation."""
    z = _normal_quantile(p)
    dof = 2.0 * a
    c = 2.0 / (9.0 * dof)
    x = dof * (1.0 - c + z * math.sqrt(c)) ** 3
    return x / 2.0 if x > 0.0 else math.exp((math.log(p) + math.lgamma(a + 1.0)) / a)


def _normal_quantile(p: float) -> float:
    """Return a rough standard normal quantile (Abramowitz & Stegun 26.2.23, error < 4.5e-4)."""
    q = min(p, 1.0 - p)
    t = math.sqrt(-2.0 * math.log(q))
    z = t - (2.515517 + 0.802853 * t + 0.010328 * t * t) / (
        1.0 + 1.432788 * t + 0.189269 * t * t + 0.001308 * t ** 3)
    return z if p > 0.5 else -z


def _check_binom(n: int, p: float) -> None:
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise ValueError(f'binomial n must be an integer >= 0, got {n!r}')
    if not 0.0 <= p <= 1.0:
        raise ValueError(f'binomial p must be in [0, 1], got {p!r}')


def _binom_pmfs(n: int, p: float) -> list[float]:
    """``P(K = k)`` for k = 0..n, from ``math.lgamma`` (underflowing terms are 0)."""
    if p == 0.0 or p == 1.0:
        return [1.0 if k == (0 if p == 0.0 else n) else 0.0 for k in range(n + 1)]
    log_p, log_q = math.log(p), math.log1p(-p)
    head = math.lgamma(n + 1.0)
    return [math.exp(head - math.lgamma(k + 1.0) - math.lgamma(n - k + 1.0)
                     + k * log_p + (n - k) * log_q) for k in range(n + 1)]


def _running_sums(values: list[float]) -> list[float]:
    """Prefix sums with Neumaier's compensated summation (each about as exact as a float)."""
    out, total, carry = [], 0.0, 0.0
    for v in values:
        t = total + v
        carry += (total - t) + v if abs(total) >= abs(v) else (v - t) + total
        total = t
        out.append(total + carry)
    return out


def binom_cdf(k: int, n: int, p: float) -> float:
    """Binomial CDF ``P(K <= k)`` for ``K ~ Binomial(n, p)``."""
    _check_binom(n, p)
    if k < 0:
        return 0.0
    if k >= n:
        return 1.0
    return min(1.0, _running_sums(_binom_pmfs(n, p))[k])


def binom_ppf(q: float, n: int, p: float) -> int:
    """Binomial quantile: the smallest ``k`` with ``binom_cdf(k, n, p) >= q``.

    ``q`` 0 gives -1 and ``q`` 1 gives ``n``, as ``scipy.stats.binom.ppf`` does.
    """
    _check_binom(n, p)
    if not 0.0 <= q <= 1.0:
        raise ValueError(f'probability must be in [0, 1], got {q!r}')
    if q == 0.0:
        return -1
    if q == 1.0:
        return n
    for k, cdf in enumerate(_running_sums(_binom_pmfs(n, p))):
        if cdf >= q:
            return k
    return n
