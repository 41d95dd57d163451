#!/usr/bin/python3
"""The coupled ureter's results (thesis ch. 6) as plots, from a coupled run's output folder.

    /usr/bin/python3 tools/plot_coupled.py OUT_DIR

Writes, from what the run left:
- OUT_DIR/lumen_vs_time.png (lumen.csv, diagnostics: [lumen_flow]): the centre line's top speed
  and the bolus velocity (Eq 6.2, U_max / 2) beside the contractions' speed; the largest pressure
  gradient on the centre line (Eq 6.3; Fig 6.7); the reflux volume, all and behind each
  contraction (Fig 6.6);
- OUT_DIR/wall_shear_stress.png (wall_shear_stress.csv): the largest wall shear stress of each
  gap between rings along the ureter at the thesis's times 0.3, 0.6 and 1.0 s (Figs 6.4-6.5) when
  the run reached them, else at four times spread over the run;
- OUT_DIR/lumen_sections.png (lumen_sections.csv): the end state's section area and flow along
  the lumen.
Exit status 0 when at least one plot was written, 2 when none of the files is there, 3 when
matplotlib is not available.
"""
import pathlib
import sys

from plot_support import pyplot, read_columns, save

THESIS_TIMES = (0.3, 0.6, 1.0)  # s: Figs 6.4-6.5


def lumen_vs_time(plt, lumen, png):
    t = lumen["time"]
    fig, ax = plt.subplots(3, 1, figsize=(7, 9), sharex=True)
    ax[0].plot(t, lumen["centre_line_max_velocity"], label="centre line's top speed")
    ax[0].plot(t, lumen["bolus_velocity_eq_6_2"], label="bolus velocity, Eq 6.2 (U_max / 2)")
    ax[0].plot(t, lumen["bolus_velocity_section_mean"], "--", label="section mean Q / A there")
    ax[0].set_ylabel("cm/s")
    ax[0].legend(fontsize=8)
    ax[1].plot(t, lumen["pressure_gradient_max"])
    ax[1].set_ylabel("largest |grad p| on the line\n(dyn/cm3, Eq 6.3)")
    ax[2].plot(t, lumen["reflux_volume"], label="all reflux (core)")
    for name in lumen:
        if name.startswith("reflux_volume_"):
            ax[2].plot(t, lumen[name], label="behind " + name[len("reflux_volume_"):])
    ax[2].set_ylabel("reflux volume (cm3)")
    ax[2].set_xlabel("t (s)")
    ax[2].legend(fontsize=8)
    save(plt, fig, png)


def shear_along(plt, wss, png):
    times = sorted(set(wss["time_s"]))
    end = times[-1]
    wanted = [t for t in THESIS_TIMES if t <= end * (1 + 1e-9)]
    if not wanted:
        wanted = [end * k / 4 for k in (1, 2, 3, 4)]
    fig, ax = plt.subplots(figsize=(7, 4))
    for want in wanted:
        t = min(times, key=lambda s: abs(s - want))
        at = [a for a, s in zip(wss["arc_length_cm"], wss["time_s"]) if s == t]
        tau = [m for m, s in zip(wss["max_dyn_cm2"], wss["time_s"]) if s == t]
        ax.plot(at, tau, label=f"t = {t:.3g} s")
    ax.set_xlabel("arc length (cm)")
    ax.set_ylabel("largest wall shear stress (dyn/cm2)")
    ax.legend(fontsize=8)
    save(plt, fig, png)


def sections(plt, sec, png):
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax[0].plot(sec["axial_cm"], sec["area_cm2"])
    ax[0].set_ylabel("lumen section area (cm2)")
    ax[1].plot(sec["axial_cm"], sec["flow_rate_cm3_s"], label="flow")
    ax[1].plot(sec["axial_cm"], sec["backward_flow_cm3_s"], label="backward flow")
    ax[1].set_ylabel("cm3/s")
    ax[1].set_xlabel("arc length (cm)")
    ax[1].legend(fontsize=8)
    save(plt, fig, png)


def main():
    if len(sys.argv) != 2:
        print("usage: plot_coupled.py OUT_DIR", file=sys.stderr)
        return 2
    out = pathlib.Path(sys.argv[1])
    inputs = {
        "lumen.csv": ("lumen_vs_time.png", lumen_vs_time),
        "wall_shear_stress.csv": ("wall_shear_stress.png", shear_along),
        "lumen_sections.csv": ("lumen_sections.png", sections),
    }
    data = {name: read_columns(out / name) for name in inputs}
    if not any(data.values()):
        print(f"plot_coupled: none of {', '.join(inputs)} in {out}", file=sys.stderr)
        return 2
    plt = pyplot()
    if plt is None:
        print("plot_coupled: matplotlib is not available (./run setup installs it)", file=sys.stderr)
        return 3
    for name, (png, plot) in inputs.items():
        if data[name]:
            plot(plt, data[name], out / png)
            print(f"plot_coupled: {out / png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
