#!/usr/bin/env python3
"""The coupled demo (configs/demo.yaml, issue 6): it runs, leaves its outputs, and its lumen
figures agree with the solid that made them.
Usage: check_demo.py OUT (run under /usr/bin/python3: PyYAML)."""
import csv
import math
import os
import sys

import yaml

from coupled_checks import report

out = sys.argv[1]
s = yaml.safe_load(open(out + '/summary.yaml'))
c, r = s['coupling'], s['results']
rows = list(csv.DictReader(open(out + '/lumen.csv')))
col = lambda name: [float(x[name]) for x in rows]
t, front, behind, reflux = col('time'), col('front_A'), col('reflux_volume_A'), col('reflux_volume')

# The front that comes with a row is the solid's at that row's time (3.5 cm/s from 0.4 cm at
# t = 0): a lumen state one window (0.25 ms) late or early is 0.000875 cm off, far above round-off.
front_off = max(abs(f - (0.4 + 3.5 * x)) for f, x in zip(front[1:], t[1:]))
# The reflux behind A is a part of all reflux (the core's backward volume), never more.
behind_excess = max(b - a for a, b in zip(reflux, behind))
files = ['coupled.xdmf', 'fields.xdmf', 'solid_fields.xdmf', 'solid_ib_points.xdmf', 'lumen.csv',
         'lumen_sections.csv', 'wall_shear_stress.csv', 'rings.csv', 'lumen_vs_time.png',
         'wall_shear_stress.png', 'lumen_sections.png']
missing = [f for f in files if not os.path.isfile(os.path.join(out, f))]
keys = ['max_wall_shear_stress', 'reflux_volume_A', 'max_pressure_gradient', 'mean_bolus_velocity']
checks = [
    ('status', s['status'], s['status'] == 'ok'),
    ('windows', c['windows'], c['windows'] == 200 and abs(r['final_time'] - 0.05) < 1e-9),
    ('outputs missing', missing, not missing),
    ('chapter 6 keys', [k for k in keys if k not in r],
     all(k in r and math.isfinite(r[k]) for k in keys)),
    ('rows (every 0.5 ms and t = 0)', len(rows), len(rows) == 101),
    ('front_A against 0.4 + 3.5 t (cm)', front_off, front_off < 1e-9),
    ('reflux behind A - all reflux (cm3)', behind_excess, behind_excess <= 1e-15),
    # The contraction squeezes urine both ways from its front: some moves backwards behind it.
    ('reflux_volume_A > 0 (cm3)', r['reflux_volume_A'], r['reflux_volume_A'] > 0),
    # The Robin condition holds the wall by its inertia where that outweighs the viscous
    # impedance mu / h (below 1 the run is refused): one fluid step a window.
    ('robin_number', c['robin_number'], c['robin_number'] > 10),
    ('fluid_steps', c['fluid_steps'], c['fluid_steps'] == 200),
    # Bounded, balanced, held (as the coupled ureter segment, check_ureter_segment.py): the
    # urine's top speed that of the squeeze (measured 12-27 cm/s at 0.5 ms steps over 50 ms; the
    # convective limit at 0.25 ms steps is about 80).
    ('max_velocity (cm/s)', r['max_velocity'], r['max_velocity'] < 40),
    ('energy_imbalance_relative', r['energy_imbalance_relative'],
     abs(r['energy_imbalance_relative']) < 1e-10),
    ('max_divergence_scaled', r['max_divergence_scaled'], r['max_divergence_scaled'] < 1e-6),
    ('substep_force_mismatch', s['conservation']['substep_force_mismatch'],
     s['conservation']['substep_force_mismatch'] < 1e-10),
]
sys.exit(report(checks, s, 36))
