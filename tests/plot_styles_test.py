#!/usr/bin/python3
"""The campaign plots stay readable with many optimizers: every series gets its own colour (and a
line style that differs from its neighbours') for 1 to 30 series; the legend is placed outside
the axes; the series come in the plot data's order (the library's ranking, tested in
tests/results/plot_data_test.cpp), whose best-so-far traces, given at their changes, become one
value per evaluation."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from plot_common import expand, np, series_styles  # noqa: E402
import plot  # noqa: E402  (the script imports without a display)

assert sorted(plot.PLOTS) == ["calibration", "campaign", "landscape", "replay", "sensitivity",
                              "sweep"]
for n in range(1, 31):
    styles = series_styles(n)
    colours = {tuple(np.round(c, 4)) for c, _ in styles}
    assert len(colours) == n, "%d series share colours: %d distinct" % (n, len(colours))
    assert all(styles[k][1] != styles[k + 1][1] for k in range(n - 1)), "neighbours share a line style"
curve = expand([[2, 5.0], [4, 3.0], [5, None]], 6)
assert np.isnan(curve[0]) and list(curve[1:4]) == [5.0, 5.0, 3.0] and np.isnan(curve[4:]).all(), curve
assert len(expand([], 3)) == 3 and np.isnan(expand([], 3)).all()
print("ok")
