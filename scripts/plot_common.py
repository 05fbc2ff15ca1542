"""What the figure scripts share: matplotlib without a display, saving, reading CSV records."""
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:  # gaitopt plot checks first; this is for direct use
    sys.stderr.write("the gaitopt plots need matplotlib and numpy (apt-get install python3-matplotlib): %s\n" % error)
    sys.exit(2)


def save(fig, folder, name, dpi, metadata=None):
    fig.tight_layout()
    # metadata: PNG text chunks (e.g. Title), so that what a figure claims can be checked.
    fig.savefig(os.path.join(folder, name), dpi=dpi, metadata=metadata)
    plt.close(fig)


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    return header, rows


def number(cell):
    return float(cell) if cell not in ("", None) else np.nan
