#!/usr/bin/env python3
"""The coupled ureter segment's 10 ms (issue 6, test 7's first step): every window taken, none
far from converged, the wall's energy balanced, the urine divergence-free and held by the wall.
Usage: check_ureter_segment.py OUT (run under /usr/bin/python3: PyYAML)."""
import sys

import yaml

from coupled_checks import report

s = yaml.safe_load(open(sys.argv[1] + '/summary.yaml'))
c, r = s['coupling'], s['results']
checks = [
    # status ok: no window diverged (the stop at a capped residual of 1), no blow-up.
    ('status', s['status'], s['status'] == 'ok'),
    ('windows', c['windows'], c['windows'] == 20 and abs(r['final_time'] - 0.01) < 1e-9),
    # Measured 3 of 20 at the cap of 50, the worst off by 0.059 of the wall's motion: a tenth
    # bounds a window that is still an answer; a quarter of the windows at the cap.
    ('windows_at_iteration_cap', c['windows_at_iteration_cap'], c['windows_at_iteration_cap'] <= 5),
    ('residual_max', c['residual_max'], c['residual_max'] < 0.1),
    # The solid's energy ledger (kinetic + internal = external - damping work): round-off, 1e-15.
    ('energy_imbalance_relative', r['energy_imbalance_relative'],
     abs(r['energy_imbalance_relative']) < 1e-10),
    # After each projection; 1.6e-8 measured at the pressure tolerance of 1e-8.
    ('max_divergence_scaled', r['max_divergence_scaled'], r['max_divergence_scaled'] < 1e-6),
    # The forcing holds the wall: its largest slip 1.9% of the urine's top speed (0.36 of
    # 19.4 cm/s at 10 ms); 5% bounds it.
    ('slip_at_end / max_velocity', c['slip_at_end'] / r['max_velocity'],
     c['slip_at_end'] < 0.05 * r['max_velocity']),
]
sys.exit(report(checks, s, 28))
