// gaitopt report page: the styles and number formats of its charts (report.js draws them). One
// (colour, dash) per optimizer for any count, numbers as the page's tables show them, log-axis
// tick labels. Inlined before report.js by results/report_page.cpp.
(function () {
  'use strict';
  var TAB10 = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
               '#7f7f7f', '#bcbd22', '#17becf'];
  // tab20's dark shades, then its light ones (as scripts/plot_common.py's series_styles).
  var TAB20 = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
               '#7f7f7f', '#bcbd22', '#17becf', '#aec7e8', '#ffbb78', '#98df8a', '#ff9896',
               '#c5b0d5', '#c49c94', '#f7b6d2', '#c7c7c7', '#dbdb8d', '#9edae5'];
  var DASHES = [[], [6, 3], [2, 2], [8, 3, 2, 3]];

  function hexRgb(hex) {
    return [parseInt(hex.slice(1, 3), 16), parseInt(hex.slice(3, 5), 16),
            parseInt(hex.slice(5, 7), 16)];
  }
  function hslRgb(h, s, l) {
    var a = s * Math.min(l, 1 - l);
    function f(n) {
      var k = (n + h / 30) % 12;
      return Math.round(255 * (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
    }
    return [f(0), f(8), f(4)];
  }
  // CIELAB of an sRGB colour (D65), for colour differences (CIE76 Delta E: the distance in Lab).
  function lab(rgb) {
    var c = rgb.map(function (v) {
      v /= 255;
      return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4);
    });
    var xyz = [(0.4124 * c[0] + 0.3576 * c[1] + 0.1805 * c[2]) / 0.95047,
               0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2],
               (0.0193 * c[0] + 0.1192 * c[1] + 0.9505 * c[2]) / 1.08883];
    var f = xyz.map(function (t) { return t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116; });
    return [116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])];
  }
  function deltaE(a, b) {
    var p = lab(a), q = lab(b);
    return Math.sqrt(Math.pow(p[0] - q[0], 2) + Math.pow(p[1] - q[1], 2) + Math.pow(p[2] - q[2], 2));
  }
  // More than 20 series: tab20, then colours chosen one by one from a grid of hues, saturations
  // and lightnesses (none too light to read on white), each the candidate farthest in Lab from
  // every colour chosen before it; deterministic.
  function manyColours(n) {
    var chosen = TAB20.map(hexRgb).slice(0, Math.min(n, 20)), candidates = [];
    for (var h = 0; h < 360; h += 6)
      [0.55, 0.8, 1.0].forEach(function (sat) {
        [0.28, 0.38, 0.48, 0.58].forEach(function (l) { candidates.push(hslRgb(h, sat, l)); });
      });
    while (chosen.length < n) {
      var best = null, bestDistance = -1;
      candidates.forEach(function (c) {
        var d = Infinity;
        chosen.forEach(function (o) { d = Math.min(d, deltaE(c, o)); });
        if (d > bestDistance) { bestDistance = d; best = c; }
      });
      chosen.push(best);
    }
    return chosen;
  }
  var MARKERS = ['circle', 'rect', 'triangle', 'rectRot', 'crossRot', 'star', 'cross'];
  // A distinct (colour, dash, marker) per optimizer for any count: tab10, tab20, then colours as
  // far apart as a greedy choice finds (manyColours); the dash cycles every 4 series and the
  // marker every 7, so series of alike colours differ in their dash or marker too.
  function styles(names) {
    var style = {};
    var many = names.length > 20 ? manyColours(names.length) : null;
    names.forEach(function (name, k) {
      var rgb = names.length <= 10 ? hexRgb(TAB10[k])
          : names.length <= 20 ? hexRgb(TAB20[k]) : many[k];
      style[name] = {
        rgb: rgb,
        color: 'rgb(' + rgb.join(',') + ')',
        band: 'rgba(' + rgb.join(',') + ',0.13)',
        dash: DASHES[k % DASHES.length],
        marker: MARKERS[k % MARKERS.length]
      };
    });
    return style;
  }
  // The smallest colour difference (CIE76 Delta E) between two series of `names` with the same
  // dash and marker, and over all pairs (for the docs and the tests).
  function minimumDifference(names) {
    var st = styles(names), list = names.map(function (n) { return st[n]; });
    var same = Infinity, all = Infinity;
    for (var i = 0; i < list.length; ++i)
      for (var j = 0; j < i; ++j) {
        var d = deltaE(list[i].rgb, list[j].rgb);
        all = Math.min(all, d);
        if (list[i].dash === list[j].dash && list[i].marker === list[j].marker) same = Math.min(same, d);
      }
    return {all: all, sameDashAndMarker: same};
  }

  // Numbers as the tables show them: 4 significant digits.
  function fmt(v) {
    if (v === null || v === undefined || !isFinite(v)) return '-';
    var a = Math.abs(v);
    if (a === 0 || (a >= 1e-4 && a < 1e6)) return String(parseFloat(Number(v).toPrecision(4)));
    return Number(v).toExponential(3).replace(/\.?0+e/, 'e').replace('e+', 'e');
  }
  function points(xs, ys) {
    return xs.map(function (x, i) { return {x: x, y: ys[i] === undefined ? null : ys[i]}; });
  }
  function allPositive(lists) {
    var any = false;
    for (var i = 0; i < lists.length; ++i) {
      for (var j = 0; j < lists[i].length; ++j) {
        var v = lists[i][j];
        if (v === null) continue;
        if (!(v > 0)) return false;
        any = true;
      }
    }
    return any;
  }

  // Tick labels: the default on a linear axis; on a log axis only 1, 2 and 5 times a power of
  // ten (only the powers when the axis spans more than four decades).
  function tick(value, index, ticks) {
    if (this.type !== 'logarithmic')
      return Chart.Ticks.formatters.numeric.call(this, value, index, ticks);
    if (!(value > 0)) return '';
    var power = Math.pow(10, Math.floor(Math.log10(value) + 1e-9));
    var mantissa = Math.round(value / power * 1000) / 1000;
    var wide = this.max / this.min > 1e4;
    return mantissa === 1 || (!wide && (mantissa === 2 || mantissa === 5)) ? fmt(value) : '';
  }
  window.gaitoptReportStyle = {
    styles: styles, fmt: fmt, tick: tick, points: points, allPositive: allPositive,
    deltaE: deltaE, minimumDifference: minimumDifference
  };
})();
