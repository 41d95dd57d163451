"""What the plot tools share: a CSV series as columns, headless pyplot, and saving a figure."""
import csv


def read_columns(path):
    """{column: [float, ...]} of a CSV file with a header, or None when it is missing or has no
    rows."""
    if not path.is_file():
        return None
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return None
    columns = {name: [] for name in rows[0]}
    for row in rows[1:]:
        for name, value in zip(rows[0], row):
            columns[name].append(float(value))
    return columns


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display), or None when matplotlib is missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    return plt


def save(plt, fig, png, dpi=120):
    fig.tight_layout()
    fig.savefig(png, dpi=dpi)
    plt.close(fig)
