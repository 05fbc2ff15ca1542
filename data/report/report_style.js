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
  // A distinct (colour, dash) per optimizer for any count: tab10, tab20, then hues a golden
  // angle apart in two lightnesses; the dash cycles every series, so neighbours differ in both.
  function styles(names) {
    var style = {};
    names.forEach(function (name, k) {
      var rgb = names.length <= 10 ? hexRgb(TAB10[k])
          : names.length <= 20 ? hexRgb(TAB20[k])
          : hslRgb((k * 137.508) % 360, 0.72, k % 2 ? 0.58 : 0.40);
      style[name] = {
        color: 'rgb(' + rgb.join(',') + ')',
        band: 'rgba(' + rgb.join(',') + ',0.13)',
        dash: DASHES[k % DASHES.length]
      };
    });
    return style;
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
    styles: styles, fmt: fmt, tick: tick, points: points, allPositive: allPositive
  };
})();
