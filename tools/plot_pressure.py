#!/usr/bin/python3
"""Contact pressure at the probes against time (thesis Fig 5.6) and the probe ring's outer radius
change and lumen area fraction (Fig 5.7), from a solid run's probes.csv.

    /usr/bin/python3 tools/plot_pressure.py OUT_DIR

Writes OUT_DIR/pressure_vs_time.png and OUT_DIR/probe_ring_vs_time.png. The shaded bands are the
clinical ranges the thesis quotes (../shared/reference/clinical.csv): resting pressure 1-6 mmHg
and peak pressure 20-40 mmHg (Kiil, thesis 1.5.4 and 5.2). Exit status 0 on success, 2 for a
missing or empty probes.csv, 3 when matplotlib is not available.
"""
import pathlib
import sys

from plot_support import pyplot, read_columns, save

RESTING_MMHG = (1.0, 6.0)  # Kiil; thesis 1.5.4, 5.2
PEAK_MMHG = (20.0, 40.0)   # Kiil; thesis 1.5.4, 5.2
CLOSED_FRACTION = 0.06     # 0.12 of 2 mm^2 (thesis 1.5.2)


def probe_names(columns):
    suffix = "_contact_pressure_mmHg"
    return [c[: -len(suffix)] for c in columns if c.endswith(suffix)]


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = pathlib.Path(argv[1])
    columns = read_columns(out / "probes.csv")
    if not columns:
        print(f"plot_pressure: no samples in {out / 'probes.csv'}", file=sys.stderr)
        return 2
    plt = pyplot()
    if plt is None:
        print("plot_pressure: matplotlib is not available", file=sys.stderr)
        return 3
    t = columns["time_s"]
    names = probe_names(columns)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.axhspan(*RESTING_MMHG, color="tab:green", alpha=0.12, label="clinical resting 1-6 mmHg")
    ax.axhspan(*PEAK_MMHG, color="tab:red", alpha=0.10, label="clinical peak 20-40 mmHg")
    for i, name in enumerate(names):
        colour = f"C{i}"
        ax.plot(t, columns[f"{name}_contact_pressure_mmHg"], color=colour, alpha=0.3, lw=0.8,
                label=f"{name} raw")
        smoothed = columns.get(f"{name}_contact_pressure_smoothed_mmHg")
        if smoothed:
            ax.plot(t, smoothed, color=colour, lw=2.2, label=f"{name} Savitzky-Golay")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("contact pressure (mmHg)")
    ax.set_title("Contact pressure at the probes (thesis Fig 5.6)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    save(plt, fig, out / "pressure_vs_time.png")

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for i, name in enumerate(names):
        top.plot(t, columns[f"{name}_outer_radius_change_cm"], color=f"C{i}", label=name)
        bottom.plot(t, columns[f"{name}_lumen_area_fraction"], color=f"C{i}", label=name)
    bottom.axhline(CLOSED_FRACTION, color="k", ls="--", lw=0.8, label="closed (0.06)")
    top.set_ylabel("outer radius change (cm)")
    top.set_title("The probe's ring (thesis Fig 5.7)")
    bottom.set_ylabel("lumen area / reference")
    bottom.set_xlabel("time (s)")
    for a in (top, bottom):
        a.grid(alpha=0.3)
        a.legend(loc="best", fontsize=8)
    save(plt, fig, out / "probe_ring_vs_time.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
