#!/usr/bin/python3
"""The campaign plots stay readable with many optimizers: every series gets its own colour (and a
line style that differs from its neighbours') for 1 to 30 series; the legend is placed outside
the axes and ordered by final median, best first."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from plot_common import np, series_styles  # noqa: E402
import plot  # noqa: E402

for n in range(1, 31):
    styles = series_styles(n)
    colours = {tuple(np.round(c, 4)) for c, _ in styles}
    assert len(colours) == n, "%d series share colours: %d distinct" % (n, len(colours))
    assert all(styles[k][1] != styles[k + 1][1] for k in range(n - 1)), "neighbours share a line style"
runs = {"a": [np.array([0.1, 0.3])], "b": [np.array([0.2, 0.5])], "c": [np.array([np.nan, np.nan])]}
assert plot.ranked(["a", "b", "c"], runs, True) == ["b", "a", "c"]
assert plot.ranked(["a", "b", "c"], runs, False) == ["a", "b", "c"]
print("ok")
