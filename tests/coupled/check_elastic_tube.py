#!/usr/bin/python3
"""Issue 6, test 1: the coupled elastic tube (configs/coupled_tube.yaml) against its solid alone
(tests/coupled/tube_solid_alone.yaml), 10 Ba on the lumen.

usage: check_elastic_tube.py COUPLED_DIR ALONE_DIR

1. It settles to the solid's own answer: the lumen's volume change at the end within 5% of the
   solid alone's, and the outer radial displacement at mid-length within 5%.
2. The volume that entered the lumen (the fluid's flow through its sections two cells inside
   the openings, integrated) equals the lumen's volume change between those sections (the
   solid's rings) within 2% at the end. Through the openings on the faces themselves more
   enters (printed, not bounded): in the first two cells the pressure difference across the
   wall meets kernels the face cuts in half, and some urine leaks out through the wall's ends.
3. The settling time, the e-folding time of the volume's approach to its own asymptote (fitted
   past half the change), within 30% of R_hyd C in the form this tube takes: R_hyd = 8 mu L /
   (pi r^4) and C = dV/dp spread along the tube as the solid alone gives it ring by ring (zero
   at the clamped ends), fed from both openings: the slowest mode of that Poiseuille line,
   C'(z) dp/dt = d2p/dz2 / R', which for a uniform C' is R_hyd C / pi^2 (the lumped R_hyd C is
   its scale; the factor is this tube's own, and the script prints it).
"""
import csv
import math
import sys

import numpy as np
import yaml

coupled, alone = sys.argv[1], sys.argv[2]
DP = 10.0  # Ba, the scenes' lumen pressure over the ambient


def rings(path):
    """{time: (arc lengths, lumen areas, reference areas)}"""
    out = {}
    for r in csv.DictReader(open(path)):
        t = float(r['time_s'])
        a = float(r['lumen_area_cm2'])
        out.setdefault(t, []).append((float(r['arc_length_cm']), a, a / float(r['lumen_area_fraction'])))
    return {t: tuple(np.array(c) for c in zip(*sorted(v))) for t, v in out.items()}


def dv(s, a, a0):
    return np.trapz(a - a0, s)


scene = yaml.safe_load(open(f'{coupled}/scene.yaml'))
mu = float(str(scene['fluid']['viscosity']).split()[0])
summary = yaml.safe_load(open(f'{coupled}/summary.yaml'))
alone_summary = yaml.safe_load(open(f'{alone}/summary.yaml'))
fails = []
if summary['status'] != 'ok':
    fails.append(f"coupled run: status {summary['status']}: {summary.get('error')}")
    print('\n'.join('FAIL ' + f for f in fails))
    sys.exit(1)

static = rings(f'{alone}/rings.csv')
s_st, a_st, a0_st = static[max(static)]
dv_static = dv(s_st, a_st, a0_st)
series = rings(f'{coupled}/rings.csv')
times = np.array(sorted(series))
dvs = np.array([dv(*series[t]) for t in times])

# 1. The end state against the solid alone.
e1 = abs(dvs[-1] - dv_static) / dv_static
ur = summary['results']['outer_radial_displacement_mid']
ur_alone = alone_summary['results']['outer_radial_displacement_mid']
e1r = abs(ur - ur_alone) / abs(ur_alone)
print(f'volume change: coupled {dvs[-1]:.6e}, solid alone {dv_static:.6e} cm3: {100 * e1:.2f}% (bound 5%)')
print(f'outer radial displacement at mid: coupled {ur:.6e}, alone {ur_alone:.6e} cm: {100 * e1r:.2f}% (bound 5%)')
if not e1 < 0.05: fails.append('volume change off the solid alone\'s by more than 5%')
if not e1r < 0.05: fails.append('mid displacement off the solid alone\'s by more than 5%')

# 2. The volume that entered: through the faces' openings, and through the sections two cells in.
rows = list(csv.DictReader(open(f'{coupled}/series.csv')))
t_f = np.array([float(r['time_s']) for r in rows])


def entered(lo, hi):
    q = np.array([float(r[f'flow_rate_{lo}']) - float(r[f'flow_rate_{hi}']) for r in rows])
    v = np.concatenate([[0.0], np.cumsum(0.5 * (q[1:] + q[:-1]) * np.diff(t_f))])
    return float(np.interp(times[-1], t_f, v))


def dv_between(s, a, a0, lo, hi):
    z = np.linspace(lo, hi, 4001)
    return np.trapz(np.interp(z, s, a - a0), z)


planes = {p['name']: p['at'] for p in scene['fluid']['flow_rates']}
at = lambda name: float(str(planes[name]).split()[0])
v_face = entered('opening_lo', 'opening_hi')
print(f'entered through the openings on the faces {v_face:.6e} cm3 against the lumen\'s change '
      f'{dvs[-1]:.6e}: {100 * (v_face - dvs[-1]) / dvs[-1]:+.2f}% (the leak at the wall\'s ends)')
lo, hi = at('lumen_lo'), at('lumen_hi')
v_in = entered('lumen_lo', 'lumen_hi')
dv_in = dv_between(*series[times[-1]], lo, hi)
e2 = abs(v_in - dv_in) / dv_in
print(f'entered the lumen (sections at {lo} and {hi} cm) {v_in:.6e} cm3 against its change between '
      f'them {dv_in:.6e}: {100 * e2:.2f}% (bound 2%)')
if not e2 < 0.02: fails.append('volume entered off the lumen\'s change by more than 2%')

# 3. The settling time: V(t) = V_inf - A exp(-t / tau) fitted (least squares in V_inf and A for
# each tau of a fine scan) where the volume has passed half its last value, its own asymptote
# (the end state's few per cent from the solid alone's would bias a fit against that).
fit = dvs >= 0.5 * dvs[-1]
if fit.sum() < 6:
    fails.append(f'settling: only {fit.sum()} samples past half the volume change')
    tau = float('nan')
else:
    best = None
    for trial in np.geomspace(1e-4, 1.0, 4001):
        design = np.vstack([np.ones(fit.sum()), -np.exp(-times[fit] / trial)]).T
        coef = np.linalg.lstsq(design, dvs[fit], rcond=None)[0]
        r2 = float(np.sum((design @ coef - dvs[fit]) ** 2))
        if best is None or r2 < best[0]:
            best = (r2, trial, coef[0])
    tau, v_inf = best[1], best[2]
    print(f'fitted asymptote {v_inf:.6e} cm3 ({100 * (v_inf - dv_static) / dv_static:+.2f}% from the solid alone)')
radius = math.sqrt(a0_st.mean() / math.pi)
length = s_st[-1] - s_st[0]
r_hyd = 8 * mu * length / (math.pi * radius ** 4)
c_total = dv_static / DP
# The Poiseuille line: nodes at the rings, the end rings held at DP (the openings).
c_per = (a_st - a0_st) / DP  # cm2/Ba, per unit length
dz = np.diff(s_st)
n = len(s_st)
r_per = 8 * mu / (math.pi * radius ** 4)
k = np.zeros((n - 2, n - 2))
m = np.zeros(n - 2)
for i in range(1, n - 1):
    g_lo, g_hi = 1 / (r_per * dz[i - 1]), 1 / (r_per * dz[i])
    k[i - 1, i - 1] = g_lo + g_hi
    if i > 1: k[i - 1, i - 2] = -g_lo
    if i < n - 2: k[i - 1, i] = -g_hi
    m[i - 1] = c_per[i] * 0.5 * (dz[i - 1] + dz[i])
lam = np.linalg.eigvals(np.diag(1 / m) @ k).real
tau_line = 1.0 / lam.min()
e3 = abs(tau - tau_line) / tau_line
print(f'R_hyd {r_hyd:.4e} Ba s/cm3, C {c_total:.4e} cm3/Ba, R_hyd C {r_hyd * c_total * 1e3:.3f} ms; '
      f'the line\'s slowest mode {tau_line * 1e3:.3f} ms ({tau_line / (r_hyd * c_total):.4f} R_hyd C)')
print(f'settling time (fitted) {tau * 1e3:.3f} ms: {100 * e3:.1f}% from the line\'s (bound 30%)')
if not e3 < 0.30: fails.append('settling time off R_hyd C (the line\'s) by more than 30%')
for f in fails:
    print('FAIL ' + f)
sys.exit(1 if fails else 0)
