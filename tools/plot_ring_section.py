#!/usr/bin/python3
"""One ring's cross-section at several field outputs of a solid run: its node layers (lumen first)
drawn in the ring's best-fit plane, one panel per output (Fig 5.8's view of a section).

    /usr/bin/python3 tools/plot_ring_section.py OUT.png RUN_DIR RING AROUND LAYERS STEP [STEP ...]

RUN_DIR holds fields.h5 (output.fields_every); RING is the ring index, AROUND and LAYERS the
section's nodes around and node layers through the wall (summary.yaml: mesh.around, mesh.layers;
node (ring, layer, j) is (ring * LAYERS + layer) * AROUND + j); each STEP is a field output's
index (step_N in fields.h5). Exit status 0 on success, 2 for bad arguments or a missing file, 3 when
h5py, NumPy or matplotlib is not available.
"""
import pathlib
import re
import sys


def main(argv):
    if len(argv) < 7:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        import h5py
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError as e:
        print(f"plot_ring_section: {e}; run under /usr/bin/python3 after ./run setup", file=sys.stderr)
        return 3
    out, run = pathlib.Path(argv[1]), pathlib.Path(argv[2])
    try:
        ring, around, layers = int(argv[3]), int(argv[4]), int(argv[5])
        steps = [int(s) for s in argv[6:]]
    except ValueError:
        print("plot_ring_section: RING, AROUND, LAYERS and STEP must be integers", file=sys.stderr)
        return 2
    fields = run / "fields.h5"
    if not fields.exists():
        print(f"plot_ring_section: {fields} not found", file=sys.stderr)
        return 2
    xdmf = run / "fields.xdmf"
    times = re.findall(r'<Time Value="([^"]+)"', xdmf.read_text()) if xdmf.exists() else []
    with h5py.File(fields, "r") as f:
        fig, axes = plt.subplots(1, len(steps), figsize=(4.5 * len(steps), 4.5), squeeze=False)
        first = ring * layers * around
        # The plane of the first step's ring, so that every panel is seen from the same side.
        x0 = f["step_0"]["positions"][first : first + layers * around]
        _, _, vt = np.linalg.svd(x0 - x0.mean(0))
        for ax, step in zip(axes[0], steps):
            group = f.get(f"step_{step}")
            if group is None:
                print(f"plot_ring_section: {fields} has no step_{step}", file=sys.stderr)
                return 2
            x = group["positions"][first : first + layers * around]
            p = (x - x.mean(0)) @ vt[:2].T
            for layer in range(layers):
                q = p[layer * around : (layer + 1) * around]
                q = np.vstack([q, q[:1]])
                ax.plot(q[:, 0], q[:, 1], "o-", ms=2.5, lw=1, label="lumen" if layer == 0 else None)
            when = f"t = {float(times[step]):.2f} s" if step < len(times) else f"output {step}"
            ax.set_title(f"ring {ring}, {when}")
            ax.set_aspect("equal")
            ax.set_xlabel("cm")
        fig.tight_layout()
        fig.savefig(out, dpi=90)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
