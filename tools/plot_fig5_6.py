#!/usr/bin/python3
"""Our Fig 5.6: the smoothed contact pressure at one probe of several chapter-5 runs on one plot,
with the clinical bands (resting 1-6 mmHg, peak 20-40 mmHg, Kiil; thesis 1.5.4 and 5.2).

    /usr/bin/python3 tools/plot_fig5_6.py OUT.png PROBE LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Each RUN_DIR is a solid run's out dir (its probes.csv). The pulse durations in the legend are the
summary's `<probe>_pulse_duration_s`. Exit status 0 on success, 2 for bad arguments or a missing
probes.csv, 3 when matplotlib is not available.
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from plot_pressure import PEAK_MMHG, RESTING_MMHG, read_columns  # noqa: E402


def pulse_duration(run_dir, probe):
    summary = pathlib.Path(run_dir) / "summary.yaml"
    if not summary.exists():
        return None
    for line in summary.read_text().splitlines():
        key, _, value = line.strip().partition(":")
        if key == f"{probe}_pulse_duration_s":
            try:
                return float(value)
            except ValueError:
                return None
    return None


def main(argv):
    if len(argv) < 4 or any("=" not in a for a in argv[3:]):
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    out, probe = pathlib.Path(argv[1]), argv[2]
    runs = [a.split("=", 1) for a in argv[3:]]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_fig5_6: matplotlib is not available", file=sys.stderr)
        return 3
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.axhspan(*RESTING_MMHG, color="0.85", label="resting 1-6 mmHg (Kiil)")
    ax.axhspan(*PEAK_MMHG, color="#fde2c8", label="peak 20-40 mmHg (Kiil)")
    for label, run_dir in runs:
        columns = read_columns(pathlib.Path(run_dir) / "probes.csv")
        key = f"{probe}_contact_pressure_smoothed_mmHg"
        if columns is None or key not in columns:
            print(f"plot_fig5_6: {run_dir}/probes.csv: no column {key}", file=sys.stderr)
            return 2
        d = pulse_duration(run_dir, probe)
        text = f"{label} (pulse {d:.2f} s)" if d is not None else label
        ax.plot(columns["time_s"], columns[key], label=text)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"contact pressure at '{probe}' (mmHg)")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
