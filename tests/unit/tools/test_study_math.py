"""Unit tests of common/tools/study_math.py: observed order, Richardson extrapolation, GCI.

Run: /usr/bin/python3 -m unittest discover -s tests/unit/tools -p 'test_study_math.py'
"""

import math
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "common" / "tools"))
import study_math as sm  # noqa: E402


def model(f0, c, p):
    """f(h) = f0 + C h^p: the asymptotic error model every formula here is exact for."""
    return lambda h: f0 + c * h ** p


class RefinementRatios(unittest.TestCase):
    def test_count_ratio_is_fine_over_coarse(self):
        self.assertEqual(sm.refinement_ratios([16, 24, 36], "count"), [1.5, 1.5])

    def test_size_ratio_is_coarse_over_fine(self):
        r = sm.refinement_ratios([0.4, 0.2, 0.1], "size")
        self.assertAlmostEqual(r[0], 2.0, places=15)
        self.assertAlmostEqual(r[1], 2.0, places=15)

    def test_total_count_in_d_dimensions(self):
        # Celik et al. (2008) Table 1: N = 4500, 8000, 18000 cells in 2-D give r32 = 4/3, r21 = 1.5.
        r = sm.refinement_ratios([4500, 8000, 18000], "count", dimensions=2)
        self.assertAlmostEqual(r[0], 4.0 / 3.0, places=14)
        self.assertAlmostEqual(r[1], 1.5, places=14)

    def test_bad_input(self):
        with self.assertRaises(ValueError):
            sm.refinement_ratios([1, 2], "spacing")
        with self.assertRaises(ValueError):
            sm.refinement_ratios([0, 2], "count")


class ConstantRatio(unittest.TestCase):
    """Synthetic sequences with a constant ratio: p and f0 recovered to rounding."""

    def check(self, f0, c, p, hs):
        f = model(f0, c, p)
        values = [f(h) for h in hs]                      # coarse -> fine
        ratios = [hs[k] / hs[k + 1] for k in range(len(hs) - 1)]
        est = sm.three_level_estimate(values, ratios)
        self.assertEqual(est.convergence, sm.MONOTONE)
        self.assertAlmostEqual(est.order, p, delta=1e-10)
        self.assertAlmostEqual(est.extrapolated, f0, delta=1e-10 * max(1.0, abs(f0)))
        return est

    def test_second_order_halving(self):
        self.check(1.0, 0.5, 2.0, [0.4, 0.2, 0.1])

    def test_first_order_from_above_negative_constant(self):
        self.check(-3.25, -2.0, 1.0, [1 / 8, 1 / 16, 1 / 32])

    def test_fractional_order_ratio_three_halves(self):
        self.check(10.0, 4.0, 1.37, [1 / 10, 1 / 15, 1 / 22.5])

    def test_uses_the_three_finest_of_more_levels(self):
        # A coarse level off the model must not affect the estimate.
        f = model(2.0, 1.0, 2.0)
        values = [99.0, f(0.2), f(0.1), f(0.05)]
        est = sm.three_level_estimate(values, [2.0, 2.0, 2.0])
        self.assertAlmostEqual(est.order, 2.0, delta=1e-10)
        self.assertAlmostEqual(est.extrapolated, 2.0, delta=1e-10)

    def test_closed_form(self):
        # f = 1 + h^2 at h = 1, 1/2, 1/4: differences 0.75, 0.1875; ratio 4 = 2^2.
        self.assertAlmostEqual(sm.observed_order_constant_ratio(1.0625, 1.25, 2.0, 2.0), 2.0,
                               delta=1e-15)


class NonConstantRatio(unittest.TestCase):
    """Celik et al.'s iteration (and its bisection fallback) on uneven ratios."""

    def check(self, f0, c, p, hs):
        f = model(f0, c, p)
        values = [f(h) for h in hs]
        ratios = [hs[k] / hs[k + 1] for k in range(len(hs) - 1)]
        self.assertFalse(sm.is_constant_ratio(ratios[-1], ratios[-2]))
        est = sm.three_level_estimate(values, ratios)
        self.assertEqual(est.convergence, sm.MONOTONE)
        self.assertAlmostEqual(est.order, p, delta=1e-10)
        self.assertAlmostEqual(est.extrapolated, f0, delta=1e-10 * max(1.0, abs(f0)))

    def test_mesh_counts_16_24_34(self):
        self.check(1.0, 0.5, 2.0, [1 / 16, 1 / 24, 1 / 34])

    def test_first_order_uneven(self):
        self.check(5.0, -3.0, 1.0, [0.3, 0.2, 0.11])

    def test_fractional_order(self):
        self.check(0.0271, 0.8, 1.6, [0.5, 0.3, 0.21])

    def test_very_uneven_ratios_use_bisection_fallback(self):
        # ln r32 > 2 ln r21: the fixed-point map does not contract; the answer must still be exact.
        self.check(1.0, 1.0, 2.0, [1.0, 1 / 4, 1 / 5])

    def test_fixed_point_agrees_with_bisection(self):
        f = model(1.0, 0.5, 1.8)
        f3, f2, f1 = f(0.3), f(0.2), f(0.13)
        r32, r21 = 0.3 / 0.2, 0.2 / 0.13
        p_fp = sm.observed_order_celik(f1, f2, f3, r21, r32)
        p_bi = sm._bisect_order(math.log((f3 - f2) / (f2 - f1)), r21, r32, 1e-14)
        self.assertAlmostEqual(p_fp, 1.8, delta=1e-10)
        self.assertAlmostEqual(p_bi, 1.8, delta=1e-10)


class ConvergenceKinds(unittest.TestCase):
    def test_oscillatory_is_reported_not_nan(self):
        est = sm.three_level_estimate([1.2, 0.9, 1.05], [2.0, 2.0])
        self.assertEqual(est.convergence, sm.OSCILLATORY)
        self.assertIsNone(est.order)
        self.assertIsNone(est.extrapolated)
        self.assertIsNone(est.gci_fine)
        self.assertEqual(est.order_text(), "oscillatory")

    def test_oscillatory_with_uneven_ratios(self):
        est = sm.three_level_estimate([1.0, 2.0, 1.5], [1.5, 1.3])
        self.assertEqual(est.order_text(), "oscillatory")

    def test_monotone_divergence_has_negative_order(self):
        # differences grow: 0.1 then 0.2 under constant r = 2 -> p = ln(0.5)/ln 2 = -1
        est = sm.three_level_estimate([1.0, 1.1, 1.3], [2.0, 2.0])
        self.assertEqual(est.convergence, sm.DIVERGENT)
        self.assertAlmostEqual(est.order, -1.0, delta=1e-12)
        self.assertIsNone(est.extrapolated)

    def test_divergence_with_uneven_ratios(self):
        f = lambda h: 1.0 + h ** -0.5  # noqa: E731  p = -0.5
        hs = [0.3, 0.2, 0.13]
        est = sm.three_level_estimate([f(h) for h in hs], [1.5, 0.2 / 0.13])
        self.assertEqual(est.convergence, sm.DIVERGENT)
        self.assertAlmostEqual(est.order, -0.5, delta=1e-10)

    def test_constant(self):
        est = sm.three_level_estimate([3.0, 3.0, 3.0], [2.0, 2.0])
        self.assertEqual(est.convergence, sm.CONSTANT)
        self.assertEqual(est.extrapolated, 3.0)
        self.assertEqual(est.gci_fine, 0.0)
        self.assertEqual(est.order_text(), "")

    def test_degenerate(self):
        est = sm.three_level_estimate([2.0, 3.0, 3.0], [2.0, 2.0])
        self.assertEqual(est.convergence, sm.DEGENERATE)
        self.assertEqual(est.order_text(), "degenerate")

    def test_missing_level(self):
        est = sm.three_level_estimate([1.0, None, 1.1], [2.0, 2.0])
        self.assertEqual(est.convergence, sm.MISSING)
        est = sm.three_level_estimate([1.0, float("nan"), 1.1], [2.0, 2.0])
        self.assertEqual(est.convergence, sm.MISSING)

    def test_needs_three_levels(self):
        with self.assertRaises(ValueError):
            sm.three_level_estimate([1.0, 2.0], [2.0])


class ExtrapolationAndGci(unittest.TestCase):
    def test_richardson_by_hand(self):
        # f1 = 1.01, f2 = 1.04, r = 2, p = 2: f_ext = 1.01 + (1.01 - 1.04)/3 = 1.0
        self.assertAlmostEqual(sm.richardson_extrapolate(1.01, 1.04, 2.0, 2.0), 1.0, delta=1e-15)

    def test_gci_by_hand(self):
        # 1.25 * |(1.01 - 1.04)/1.01| / (2^2 - 1) = 1.25 * 0.0297029703 / 3 = 0.0123762376
        self.assertAlmostEqual(sm.gci_fine(1.01, 1.04, 2.0, 2.0), 1.25 * 0.03 / 1.01 / 3.0,
                               delta=1e-16)
        self.assertAlmostEqual(sm.gci_fine(1.01, 1.04, 2.0, 2.0), 0.012376237623762377,
                               delta=1e-15)

    def test_gci_safety_factor_and_zero_value(self):
        self.assertAlmostEqual(sm.gci_fine(1.01, 1.04, 2.0, 2.0, safety_factor=3.0),
                               3.0 * 0.03 / 1.01 / 3.0, delta=1e-16)
        self.assertIsNone(sm.gci_fine(0.0, 0.1, 2.0, 2.0))

    def test_gci_bounds_the_true_error_on_the_model(self):
        # On an exact power law, f_ext is f0 and GCI = Fs * |f1 - f0| / |f1|.
        f = model(1.0, 0.5, 2.0)
        est = sm.three_level_estimate([f(0.4), f(0.2), f(0.1)], [2.0, 2.0])
        self.assertAlmostEqual(est.gci_fine, 1.25 * abs(f(0.1) - 1.0) / f(0.1), delta=1e-13)
        self.assertAlmostEqual(est.extrapolated_rel_error, abs(f(0.1) - 1.0), delta=1e-13)

    def test_celik_worked_example(self):
        # Celik et al. (2008) Table 1, first column (reattachment length, 2-D, N = 18000, 8000,
        # 4500): phi1 = 6.063, phi2 = 5.972, phi3 = 5.863, r21 = 1.5, r32 = 1.333; published:
        # p = 1.53, phi_ext21 = 6.1685, e_a21 = 1.5 %, e_ext21 = 1.7 %, GCI_fine21 = 2.2 %.
        # Checked by hand too: p = 1.5336, phi_ext = 6.1685, GCI = 2.18 %. Tolerances are the
        # published rounding.
        ratios = sm.refinement_ratios([4500, 8000, 18000], "count", dimensions=2)
        est = sm.three_level_estimate([5.863, 5.972, 6.063], ratios)
        self.assertEqual(est.convergence, sm.MONOTONE)
        self.assertAlmostEqual(est.order, 1.53, delta=0.005)
        self.assertAlmostEqual(est.extrapolated, 6.1685, delta=0.0005)
        self.assertAlmostEqual(100 * est.approx_rel_error, 1.5, delta=0.05)
        self.assertAlmostEqual(100 * est.extrapolated_rel_error, 1.7, delta=0.05)
        self.assertAlmostEqual(100 * est.gci_fine, 2.2, delta=0.05)


class LevelErrorsAndLocalOrders(unittest.TestCase):
    def test_errors_against_a_reference(self):
        absolute, relative = sm.level_errors([1.5, None, 0.5], 1.0)
        self.assertEqual(absolute, [0.5, None, 0.5])
        self.assertEqual(relative, [0.5, None, 0.5])

    def test_zero_or_missing_reference(self):
        absolute, relative = sm.level_errors([0.5, -0.25], 0.0)
        self.assertEqual(absolute, [0.5, 0.25])
        self.assertEqual(relative, [None, None])
        self.assertEqual(sm.level_errors([1.0], None), ([None], [None]))

    def test_local_orders_per_triple(self):
        f = model(1.0, 0.5, 2.0)
        hs = [0.8, 0.4, 0.2, 0.1]
        cells = sm.local_orders([f(h) for h in hs], [2.0, 2.0, 2.0])
        self.assertEqual(cells[:2], [None, None])
        self.assertAlmostEqual(float(cells[2]), 2.0, delta=1e-10)
        self.assertAlmostEqual(float(cells[3]), 2.0, delta=1e-10)
        cells = sm.local_orders([1.2, 0.9, 1.05, 1.0], [2.0, 2.0, 2.0])
        self.assertEqual(cells[2], "oscillatory")


if __name__ == "__main__":
    unittest.main()
