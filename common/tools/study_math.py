"""Solution verification arithmetic for refinement studies: pure functions, no I/O.

A refinement study runs one scene at levels coarse -> fine and asks, for each scalar result f:
how fast does it converge (the observed order p), where is it going (the Richardson-extrapolated
value), and how large is the discretisation error of the finest level likely to be (the grid
convergence index). The formulas are those of

  P. J. Roache, "Verification and Validation in Computational Science and Engineering",
      Hermosa, 1998 (GCI, safety factor Fs = 1.25 for three or more grids);
  I. B. Celik, U. Ghia, P. J. Roache, C. J. Freitas, H. Coleman, P. E. Raad, "Procedure for
      estimation and reporting of uncertainty due to discretization in CFD applications",
      J. Fluids Eng. 130 (2008) 078001 (the five-step procedure, also in ASME V&V 20-2009).

Notation (Celik et al.): level 1 is the finest, 3 the coarsest of the three finest levels;
h1 < h2 < h3; r21 = h2/h1 > 1, r32 = h3/h2 > 1; eps21 = f2 - f1, eps32 = f3 - f2.

Everything here works on plain floats and lists so that the arithmetic can be tested against
synthetic sequences f(h) = f0 + C h^p without running anything.
"""

import math
from dataclasses import dataclass
from typing import List, Optional, Sequence

#: Roache's safety factor for a GCI from three or more grids (3.0 is his value for two grids).
SAFETY_FACTOR = 1.25

# Convergence kinds, as reported in study.csv.
MONOTONE = "monotone"          # 0 < eps21/eps32 < 1 (or its non-constant-ratio analogue): p > 0
OSCILLATORY = "oscillatory"    # eps32/eps21 < 0: the differences change sign, no order exists
DIVERGENT = "divergent"        # same sign, but the differences grow: p < 0
CONSTANT = "constant"          # f1 = f2 = f3: nothing to extrapolate, the error estimate is 0
DEGENERATE = "degenerate"      # exactly one difference is 0: the order is 0 or infinite
MISSING = "missing"            # a value of the three finest levels is absent or not finite


def refinement_ratios(levels: Sequence[float], size_is: str, dimensions: int = 1) -> List[float]:
    """The refinement ratio r between each consecutive pair of levels (coarse -> fine).

    A count (cells around, elements along) grows as the spacing shrinks, so r = (n_fine /
    n_coarse)^(1/dimensions); a size (h, dt) shrinks, so r = h_coarse / h_fine. `dimensions` lets a
    total cell count in d dimensions stand for the spacing (Celik et al. step 1: h ~ N^(-1/d)).
    Every r must exceed 1: levels listed fine -> coarse are a mistake worth catching early.
    """
    if size_is not in ("count", "size"):
        raise ValueError(f"size_is '{size_is}': accepted: count, size")
    if dimensions < 1:
        raise ValueError(f"dimensions {dimensions}: must be >= 1")
    ratios = []
    for k in range(1, len(levels)):
        coarse, fine = float(levels[k - 1]), float(levels[k])
        if coarse <= 0 or fine <= 0:
            raise ValueError(f"levels {coarse:g} and {fine:g}: a count or size must be positive")
        r = fine / coarse if size_is == "count" else coarse / fine
        ratios.append(r ** (1.0 / dimensions))
    return ratios


def is_constant_ratio(r21: float, r32: float, rel_tol: float = 1e-12) -> bool:
    """True when the two ratios are equal to rounding: then the order has a closed form."""
    return abs(r21 - r32) <= rel_tol * max(abs(r21), abs(r32))


def convergence_kind(f1: float, f2: float, f3: float) -> str:
    """Classifies three values (finest first) before any order is computed.

    Returns MONOTONE for differences of one sign (whether they shrink, i.e. converge, or grow, i.e.
    diverge, depends on the ratios and is decided by the sign of the order), OSCILLATORY,
    CONSTANT, DEGENERATE or MISSING. Oscillation is reported, not hidden: its log would be a NaN.
    """
    if not all(_finite(v) for v in (f1, f2, f3)):
        return MISSING
    eps21, eps32 = f2 - f1, f3 - f2
    if eps21 == 0 and eps32 == 0:
        return CONSTANT
    if eps21 == 0 or eps32 == 0:
        return DEGENERATE
    return OSCILLATORY if eps32 / eps21 < 0 else MONOTONE


def observed_order_constant_ratio(f1: float, f2: float, f3: float, r: float) -> float:
    """p = ln((f3 - f2) / (f2 - f1)) / ln r, exact for f = f0 + C h^p and a constant ratio r.

    @pre the differences have one sign (convergence_kind is MONOTONE); a negative p means divergence.
    """
    return math.log((f3 - f2) / (f2 - f1)) / math.log(r)


def _log_ratio_expm1(p: float, r32: float, r21: float) -> float:
    """ln((r32^p - 1) / (r21^p - 1)), accurate near p = 0 (where it tends to ln(ln r32 / ln r21))."""
    a32, a21 = math.log(r32), math.log(r21)
    if abs(p) < 1e-300:
        return math.log(a32 / a21)
    return math.log(math.expm1(p * a32) / math.expm1(p * a21))


def _order_residual(p: float, log_ratio: float, r21: float, r32: float) -> float:
    """Residual of ln(eps32/eps21) = p ln r21 + ln((r32^p - 1)/(r21^p - 1)) (monotone case).

    This is the model f = f0 + C h^p written for the three levels; it increases with p for any
    r21, r32 > 1, so it has exactly one root and bisection cannot miss it.
    """
    return p * math.log(r21) + _log_ratio_expm1(p, r32, r21) - log_ratio


def observed_order_celik(f1: float, f2: float, f3: float, r21: float, r32: float,
                         tol: float = 1e-14, max_iter: int = 500) -> float:
    """The observed order for a non-constant ratio: Celik et al. (2008) Eqs (3a)-(3c).

        p = [ ln|eps32/eps21| + q(p) ] / ln r21,   q(p) = ln((r21^p - s) / (r32^p - s)),
        s = sign(eps32/eps21) = 1 here,

    solved by their fixed-point iteration from q = 0. The iteration contracts when ln r32 < 2 ln r21
    and p > 0; outside that (very uneven ratios, divergence with p < 0) it is replaced by bisection
    on the same equation, which is monotone in p. Celik et al. take |...| of the bracket, which
    would hide divergence as a positive order; here the sign is kept so that p < 0 reports it.

    @pre convergence_kind(f1, f2, f3) == MONOTONE (oscillation has no order; see the caller).
    """
    log_ratio = math.log((f3 - f2) / (f2 - f1))
    a21 = math.log(r21)
    p = log_ratio / a21
    for _ in range(max_iter):
        try:
            p_next = (log_ratio - _log_ratio_expm1(p, r32, r21)) / a21
        except (ValueError, OverflowError, ZeroDivisionError):
            break
        if abs(p_next - p) <= tol * max(1.0, abs(p)):
            return p_next
        p = p_next
    return _bisect_order(log_ratio, r21, r32, tol)


def _bisect_order(log_ratio: float, r21: float, r32: float, tol: float) -> float:
    """Root of _order_residual by bracketing then bisection (the fallback of observed_order_celik)."""
    lo, hi = -1.0, 1.0
    while _order_residual(lo, log_ratio, r21, r32) > 0:
        lo *= 2.0
        if lo < -1e3:
            raise ArithmeticError("observed order below -1000: no usable order")
    while _order_residual(hi, log_ratio, r21, r32) < 0:
        hi *= 2.0
        if hi > 1e3:
            raise ArithmeticError("observed order above 1000: no usable order")
    while hi - lo > tol * max(1.0, abs(lo), abs(hi)):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if _order_residual(mid, log_ratio, r21, r32) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def observed_order(f1: float, f2: float, f3: float, r21: float, r32: float) -> float:
    """The observed order from the three finest values (finest first) and their two ratios.

    The closed form when r21 = r32, Celik's iteration otherwise. @pre MONOTONE values.
    """
    if is_constant_ratio(r21, r32):
        return observed_order_constant_ratio(f1, f2, f3, r21)
    return observed_order_celik(f1, f2, f3, r21, r32)


def richardson_extrapolate(f1: float, f2: float, r21: float, p: float) -> float:
    """f_ext = f1 + (f1 - f2) / (r21^p - 1) = (r21^p f1 - f2) / (r21^p - 1) (Celik et al. Eq 4)."""
    return f1 + (f1 - f2) / math.expm1(p * math.log(r21))


def gci_fine(f1: float, f2: float, r21: float, p: float,
             safety_factor: float = SAFETY_FACTOR) -> Optional[float]:
    """GCI_fine = Fs |(f1 - f2) / f1| / (r21^p - 1) (Roache 1998; Celik et al. Eq 5c), a fraction.

    A band the finest value's relative discretisation error is expected to lie in (about 95 %
    confidence for Fs = 1.25). None when f1 = 0: a relative error of a zero value has no meaning.
    """
    if f1 == 0:
        return None
    return safety_factor * abs((f1 - f2) / f1) / math.expm1(p * math.log(r21))


@dataclass
class ThreeLevelEstimate:
    """What the three finest levels say about one result. Fields that do not apply are None."""
    convergence: str                     # MONOTONE, OSCILLATORY, DIVERGENT, CONSTANT, ...
    order: Optional[float] = None        # observed p (negative for DIVERGENT)
    extrapolated: Optional[float] = None  # Richardson f_ext (MONOTONE; f1 for CONSTANT)
    gci_fine: Optional[float] = None     # a fraction (0.022 = 2.2 %)
    approx_rel_error: Optional[float] = None        # e_a21 = |(f1 - f2)/f1|
    extrapolated_rel_error: Optional[float] = None  # e_ext21 = |(f_ext - f1)/f_ext|

    def order_text(self) -> str:
        """The order as a table cell: a number, or the reason there is none ("oscillatory")."""
        if self.order is not None:
            return repr(self.order)
        return "" if self.convergence == CONSTANT else self.convergence


def three_level_estimate(values: Sequence[Optional[float]], ratios: Sequence[float],
                         safety_factor: float = SAFETY_FACTOR) -> ThreeLevelEstimate:
    """Order, extrapolation and GCI of one result from its values per level (coarse -> fine).

    Uses the three finest levels, as Celik et al. do: with more levels the coarse ones are
    usually outside the asymptotic range. `ratios[k]` is r between level k and k+1.
    @pre len(values) >= 3 and len(ratios) == len(values) - 1.
    """
    if len(values) < 3 or len(ratios) != len(values) - 1:
        raise ValueError("need at least 3 levels and one ratio per consecutive pair")
    f3, f2, f1 = (_as_float(v) for v in values[-3:])
    r32, r21 = ratios[-2], ratios[-1]
    kind = convergence_kind(f1, f2, f3)
    if kind == CONSTANT:
        return ThreeLevelEstimate(kind, extrapolated=f1, gci_fine=0.0, approx_rel_error=0.0,
                                  extrapolated_rel_error=0.0)
    if kind != MONOTONE:
        return ThreeLevelEstimate(kind)
    try:
        p = observed_order(f1, f2, f3, r21, r32)
    except ArithmeticError:
        return ThreeLevelEstimate(DEGENERATE)
    if p <= 0:
        return ThreeLevelEstimate(DIVERGENT, order=p)
    f_ext = richardson_extrapolate(f1, f2, r21, p)
    return ThreeLevelEstimate(
        MONOTONE, order=p, extrapolated=f_ext, gci_fine=gci_fine(f1, f2, r21, p, safety_factor),
        approx_rel_error=abs((f1 - f2) / f1) if f1 != 0 else None,
        extrapolated_rel_error=abs((f_ext - f1) / f_ext) if f_ext != 0 else None)


def local_orders(values: Sequence[Optional[float]], ratios: Sequence[float]) -> List[Optional[str]]:
    """The order from each consecutive triple, as table cells: entry k uses levels k-2, k-1, k.

    With more than three levels this shows whether the order has settled (the asymptotic range),
    which the single three-finest estimate cannot. Entries 0 and 1 are None.
    """
    cells: List[Optional[str]] = [None] * min(2, len(values))
    for k in range(2, len(values)):
        cells.append(three_level_estimate(values[k - 2:k + 1], ratios[k - 2:k]).order_text())
    return cells


def level_errors(values: Sequence[Optional[float]], reference: Optional[float]):
    """|f_k - reference| and |f_k - reference| / |reference| per level (None where unknown).

    The reference is the exact value when the study gives one, else the extrapolated value; the
    relative error (None when the reference is 0) lets results of different sizes share one plot.
    """
    absolute, relative = [], []
    for v in values:
        f = _as_float(v)
        if reference is None or not _finite(f) or not _finite(reference):
            absolute.append(None)
            relative.append(None)
            continue
        e = abs(f - reference)
        absolute.append(e)
        relative.append(e / abs(reference) if reference != 0 else None)
    return absolute, relative


def _as_float(v) -> float:
    """A value from a summary as a float; None (a failed level) becomes NaN."""
    return math.nan if v is None else float(v)


def _finite(v) -> bool:
    return v is not None and math.isfinite(v)
