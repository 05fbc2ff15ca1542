// gaitopt report page: draws the campaign's charts with Chart.js from the plot data embedded in
// the page (results/report_page.cpp writes it; docs/records.md, "Plot data", has its fields).
// Every number drawn here was computed by the library (results/report_plot_data.cpp): this file
// only draws, styles and toggles. One dataset (or one group: median and its band) per optimizer
// in every chart, so the shared legend shows and hides an optimizer everywhere at once.
(function () {
  'use strict';
  var root = document.getElementById('gaitopt-report');
  var data = JSON.parse(document.getElementById('gaitopt-report-data').textContent);
  var optimizers = data.optimizers;
  var names = optimizers.map(function (o) { return o.name; });
  var kit = window.gaitoptReportStyle;
  var style = kit.styles(names), fmt = kit.fmt, tick = kit.tick, points = kit.points;
  var allPositive = kit.allPositive;
  var SHOWN_AT_FIRST = 12;  // more optimizers than this: the best-ranked 10 are shown at first

  // Against a reference field, the optimizers this campaign ran ("mine") are shown at first
  // whatever their rank, and marked with a star wherever a name is written.
  var mine = {};
  optimizers.forEach(function (o) { if (o.mine) mine[o.name] = true; });
  var shown = {}, pinned = {};
  names.forEach(function (name, k) {
    shown[name] = names.length <= SHOWN_AT_FIRST || k < 10 || !!mine[name];
  });
  document.querySelectorAll('td.optimizer, th.optimizer').forEach(function (cell) {
    if (mine[cell.textContent.trim()]) cell.classList.add('gr-mine');
  });
  var charts = {};

  function baseOptions(xTitle, yTitle, label) {
    return {
      animation: false,
      responsive: true,
      maintainAspectRatio: false,
      interaction: {mode: 'nearest', intersect: false},
      plugins: {
        legend: {display: false},
        tooltip: {
          filter: function (item) { return !item.dataset.band; },
          callbacks: {label: label}
        }
      },
      scales: {
        x: {type: 'linear', title: {display: true, text: xTitle}, ticks: {callback: tick}},
        y: {type: 'linear', title: {display: true, text: yTitle}, ticks: {callback: tick}}
      }
    };
  }
  function make(id, datasets, options, plugins) {
    var canvas = document.getElementById('gr-' + id);
    if (!canvas) return;
    datasets.forEach(function (d) { d.hidden = hiddenIn(id, d); });
    charts[id] = new Chart(canvas.getContext('2d'),
                           {type: 'line', data: {datasets: datasets}, options: options,
                            plugins: plugins || []});
  }
  // Log/linear switches above a chart.
  function scaleSwitch(id, axis, text, on) {
    var chart = charts[id];
    var holder = document.querySelector('.gr-controls[data-for="' + id + '"]');
    if (!chart || !holder) return;
    var label = document.createElement('label');
    var box = document.createElement('input');
    box.type = 'checkbox';
    box.className = 'gr-scale';
    box.setAttribute('data-axis', axis);
    box.checked = on;
    label.appendChild(box);
    label.appendChild(document.createTextNode(' ' + text));
    holder.appendChild(label);
    chart.options.scales[axis].type = on ? 'logarithmic' : 'linear';
    box.addEventListener('change', function () {
      chart.options.scales[axis].type = box.checked ? 'logarithmic' : 'linear';
      chart.update('none');
    });
  }

  // An IQR-band switch above a chart (the bands can crowd a chart of many optimizers).
  var bandsOff = {};
  function bandSwitch(id) {
    var holder = document.querySelector('.gr-controls[data-for="' + id + '"]');
    if (!charts[id] || !holder) return;
    var label = document.createElement('label');
    var box = document.createElement('input');
    box.type = 'checkbox';
    box.className = 'gr-bands';
    box.checked = true;
    label.appendChild(box);
    label.appendChild(document.createTextNode(' IQR bands'));
    holder.appendChild(label);
    box.addEventListener('change', function () {
      bandsOff[id] = !box.checked;
      apply();
    });
  }
  function hiddenIn(id, d) {
    return (d.optimizer && !shown[d.optimizer]) || (d.band && bandsOff[id]) || false;
  }

  // Median best-so-far with the IQR band: q25 (invisible), q75 filled down to it, the median.
  function bandDatasets(key, stepped) {
    var out = [];
    optimizers.forEach(function (o) {
      var q = o[key];
      if (!q) return;
      var s = style[o.name];
      out.push({label: o.name + ' q25', optimizer: o.name, band: true, borderWidth: 0,
                pointRadius: 0, data: points(data.checkpoints, q.q25), stepped: stepped});
      out.push({label: o.name + ' q75', optimizer: o.name, band: true, borderWidth: 0,
                pointRadius: 0, fill: '-1', backgroundColor: s.band,
                data: points(data.checkpoints, q.q75), stepped: stepped});
      var offset = names.indexOf(o.name) % 6;
      out.push({label: o.name, optimizer: o.name, borderColor: s.color, backgroundColor: s.color,
                borderDash: s.dash, borderWidth: 1.8, pointStyle: s.marker,
                // A marker on every sixth checkpoint, offset per series so markers do not pile.
                pointRadius: function (ctx) { return ctx.dataIndex % 6 === offset ? 2.6 : 0; },
                pointHoverRadius: 3,
                data: points(data.checkpoints, q.median), stepped: stepped, quartiles: q});
    });
    return out;
  }
  function bandLabel(what) {
    return function (item) {
      var q = item.dataset.quartiles, i = item.dataIndex;
      return item.dataset.label + ': ' + what + ' ' + fmt(q.median[i]) + ' (IQR ' + fmt(q.q25[i]) +
             ' to ' + fmt(q.q75[i]) + ') after ' + item.parsed.x + ' evaluations';
    };
  }
  // Axis titles short enough to fit the chart's height.
  var valueName = data.maximize ? 'best feasible so far (max.)' : 'best so far (min.)';
  var logEvaluations = data.budget >= 50;

  // The convergence chart's tooltip lists every shown optimizer at the hovered evaluation (all
  // share the checkpoints; a band's datasets are left out of the list).
  var convergenceOptions = baseOptions('evaluations', 'median ' + valueName, bandLabel('median'));
  convergenceOptions.interaction = {mode: 'index', intersect: false};
  make('convergence', bandDatasets('convergence', 'after'), convergenceOptions);
  var medians = optimizers.map(function (o) { return o.convergence.median; });
  bandSwitch('convergence');
  scaleSwitch('convergence', 'x', 'log evaluations', logEvaluations);
  if (allPositive(medians)) scaleSwitch('convergence', 'y', 'log values', !data.maximize);

  // ERT against target: harder targets to the right.
  var targets = data.chart_targets.values;
  var ertOptions = baseOptions('target (harder to the right)', 'ERT (evaluations)',
                               function (item) {
                                 var o = optimizers[item.dataset.index], i = item.dataIndex;
                                 return item.dataset.label + ': ERT ' + fmt(item.parsed.y) +
                                        ' to ' + fmt(targets[i]) + ' (' +
                                        o.ert_curve.successes[i] + ' of ' + o.runs.length +
                                        ' runs reached it)';
                               });
  ertOptions.scales.x.reverse = !data.maximize;
  ertOptions.scales.y.type = 'logarithmic';
  make('ert', optimizers.map(function (o, k) {
    var s = style[o.name];
    return {label: o.name, optimizer: o.name, index: k, borderColor: s.color,
            backgroundColor: s.color, borderDash: s.dash, borderWidth: 1.6, pointRadius: 2,
            pointStyle: s.marker, data: points(targets, o.ert_curve.ert)};
  }), ertOptions);
  scaleSwitch('ert', 'x', 'log targets', data.chart_targets.spacing === 'log');

  // Fixed-budget: the median at 10 %, 25 %, 50 % and 100 % of the budget, IQR as bars; each
  // optimizer a little to the side of the budget's position so the bars do not overlap.
  var fractions = ['10%', '25%', '50%', '100%'];
  // The k-th of n shown optimizers' sideways offset (layout() sets it).
  function offset(k, n) { return n > 1 ? 0.5 * (k / (n - 1) - 0.5) : 0; }
  var iqrBars = {
    id: 'iqrBars',
    afterDatasetsDraw: function (chart) {
      var ctx = chart.ctx, y = chart.scales.y;
      chart.data.datasets.forEach(function (d, di) {
        if (!d.quartiles || !chart.isDatasetVisible(di)) return;
        var meta = chart.getDatasetMeta(di);
        ctx.save();
        ctx.strokeStyle = d.borderColor;
        ctx.lineWidth = 1.4;
        meta.data.forEach(function (pt, i) {
          var lo = d.quartiles.q25[i], hi = d.quartiles.q75[i];
          if (lo === null || hi === null) return;
          ctx.beginPath();
          ctx.moveTo(pt.x, y.getPixelForValue(lo));
          ctx.lineTo(pt.x, y.getPixelForValue(hi));
          ctx.stroke();
        });
        ctx.restore();
      });
    }
  };
  var fixedOptions = baseOptions('budget spent', 'median ' + valueName, function (item) {
    var q = item.dataset.quartiles, i = item.dataIndex;
    return item.dataset.label + ': median ' + fmt(q.median[i]) + ' (IQR ' + fmt(q.q25[i]) +
           ' to ' + fmt(q.q75[i]) + ') after ' + data.fixed_budgets[i] + ' evaluations';
  });
  fixedOptions.scales.x.min = -0.5;
  fixedOptions.scales.x.max = fractions.length - 0.5;
  fixedOptions.scales.x.afterBuildTicks = function (scale) {
    scale.ticks = fractions.map(function (f, i) { return {value: i}; });
  };
  fixedOptions.scales.x.ticks = {
    stepSize: 1,
    callback: function (v) {
      return Number.isInteger(v) && fractions[v]
          ? fractions[v] + ' (' + data.fixed_budgets[v] + ')' : '';
    }
  };
  make('fixed-budget', optimizers.map(function (o, k) {
    var s = style[o.name];
    return {label: o.name, optimizer: o.name, borderColor: s.color, backgroundColor: s.color,
            borderDash: s.dash, borderWidth: 1.2, pointRadius: 3, quartiles: o.fixed_budget,
            data: o.fixed_budget.median.map(function (m, i) {
              return {x: i + offset(k, names.length), y: m};
            })};
  }), fixedOptions, [iqrBars]);
  var fixedMedians = optimizers.map(function (o) {
    return o.fixed_budget.q25.concat(o.fixed_budget.q75);
  });
  if (allPositive(fixedMedians)) scaleSwitch('fixed-budget', 'y', 'log values', !data.maximize);

  // ECDF of (run, target) pairs against evaluations.
  var ecdfOptions = baseOptions('evaluations', 'fraction of (run, target) pairs reached',
                                function (item) {
                                  return item.dataset.label + ': ' + fmt(item.parsed.y) +
                                         ' after ' + item.parsed.x + ' evaluations';
                                });
  ecdfOptions.scales.y.min = 0;
  ecdfOptions.scales.y.max = 1;
  make('ecdf', optimizers.map(function (o) {
    var s = style[o.name];
    return {label: o.name, optimizer: o.name, borderColor: s.color, backgroundColor: s.color,
            borderDash: s.dash, borderWidth: 1.8, pointRadius: 0, pointHoverRadius: 3,
            stepped: 'after', data: points(data.checkpoints, o.ecdf)};
  }), ecdfOptions);
  scaleSwitch('ecdf', 'x', 'log evaluations', logEvaluations);

  // Final best feasible value of each run (jittered by seed), the median as a bar.
  var finalOptions = baseOptions('', 'final ' + valueName.replace(' so far', ''), function (item) {
    var d = item.dataset;
    if (d.median) return d.label + ': median ' + fmt(item.parsed.y);
    return d.label + ' seed ' + d.seeds[item.dataIndex] + ': ' + fmt(item.parsed.y);
  });
  finalOptions.interaction = {mode: 'nearest', intersect: true};
  // Only the shown optimizers have a place on the x axis (layout() sets them).
  var finalNames = names.slice();
  finalOptions.scales.x.min = -0.6;
  finalOptions.scales.x.max = names.length - 0.4;
  finalOptions.scales.x.afterBuildTicks = function (scale) {
    scale.ticks = finalNames.map(function (n, i) { return {value: i}; });
  };
  finalOptions.scales.x.ticks = {
    autoSkip: false, maxRotation: 60,
    callback: function (v) {
      return Number.isInteger(v) && finalNames[v] !== undefined ? finalNames[v] : '';
    }
  };
  finalOptions.scales.x.grid = {display: false};
  var finals = [];
  optimizers.forEach(function (o, k) {
    var s = style[o.name];
    var runs = o.runs.filter(function (r) { return r.best !== null; });
    var jitter = runs.map(function (r) { return ((r.seed * 0.6180339887) % 1 - 0.5) * 0.36; });
    finals.push({label: o.name, optimizer: o.name, showLine: false, pointRadius: 3.5,
                 borderColor: s.color, backgroundColor: s.band.replace('0.13', '0.55'),
                 seeds: runs.map(function (r) { return r.seed; }), jitter: jitter,
                 data: runs.map(function (r, i) { return {x: k + jitter[i], y: r.best}; })});
    finals.push({label: o.name, optimizer: o.name, median: true, showLine: false,
                 pointStyle: 'line', pointRadius: 13, borderWidth: 2.5, borderColor: '#222',
                 data: [{x: k, y: o.median}]});
  });
  make('final', finals, finalOptions);
  var finalValues = optimizers.map(function (o) {
    return o.runs.map(function (r) { return r.best; });
  });
  if (allPositive(finalValues)) scaleSwitch('final', 'y', 'log values', !data.maximize);

  // Two objectives: each optimizer's runs' fronts, the best known front, the reference point and
  // gaits; the hypervolume so far.
  var two = data.two_objective;
  if (two) {
    var axis = function (o) {
      return o.name + (o.maximize ? ' (maximized)' : ' (minimized)');
    };
    var frontOptions = baseOptions(axis(two.objectives[0]), axis(two.objectives[1]),
                                   function (item) {
                                     return item.dataset.label + ': ' + fmt(item.parsed.x) +
                                            ', ' + fmt(item.parsed.y);
                                   });
    frontOptions.interaction = {mode: 'nearest', intersect: true};
    var fronts = optimizers.map(function (o) {
      var s = style[o.name], pts = [];
      o.runs.forEach(function (r) {
        (r.front || []).forEach(function (p) { pts.push({x: p[0], y: p[1]}); });
      });
      return {label: o.name, optimizer: o.name, showLine: false, pointRadius: 2.5,
              borderColor: s.color, backgroundColor: s.color, data: pts};
    });
    fronts.push({label: 'best known front', showLine: true, stepped: 'before', borderWidth: 1.5,
                 borderColor: '#111', backgroundColor: '#111', pointRadius: 1.5,
                 data: two.reference_front.map(function (p) { return {x: p[0], y: p[1]}; })});
    fronts.push({label: 'hypervolume reference point', showLine: false, pointStyle: 'crossRot',
                 pointRadius: 7, borderWidth: 2, borderColor: '#111',
                 data: [{x: two.objectives[0].reference, y: two.objectives[1].reference}]});
    Object.keys(two.reference_gaits || {}).forEach(function (gait) {
      var p = two.reference_gaits[gait];
      fronts.push({label: gait + ' gait', showLine: false, pointStyle: 'triangle', pointRadius: 7,
                   borderColor: '#111', backgroundColor: 'rgba(255,255,255,0.8)', borderWidth: 1.5,
                   data: [{x: p[0], y: p[1]}]});
    });
    make('fronts', fronts, frontOptions);
    make('hypervolume', bandDatasets('hypervolume_convergence', 'after'),
         baseOptions('evaluations', 'median hypervolume so far', bandLabel('hypervolume')));
    bandSwitch('hypervolume');
    scaleSwitch('hypervolume', 'x', 'log evaluations', logEvaluations);
  }

  // The series' marker in the legend, at the middle of its line.
  function markerSvg(marker, color) {
    var fill = ' fill="' + color + '" stroke="' + color + '"';
    switch (marker) {
      case 'rect': return '<rect x="10" y="2" width="6" height="6"' + fill + '/>';
      case 'triangle': return '<polygon points="13,1 17,8 9,8"' + fill + '/>';
      case 'rectRot': return '<polygon points="13,1 17,5 13,9 9,5"' + fill + '/>';
      case 'crossRot': return '<path d="M10 2 L16 8 M16 2 L10 8" stroke-width="1.6"' + fill + '/>';
      case 'cross': return '<path d="M13 1 L13 9 M9 5 L17 5" stroke-width="1.6"' + fill + '/>';
      case 'star': return '<path d="M13 1 L13 9 M9 5 L17 5 M10 2 L16 8 M16 2 L10 8" stroke-width="1.2"' + fill + '/>';
      default: return '<circle cx="13" cy="5" r="3"' + fill + '/>';
    }
  }
  // The shared legend: one switch per optimizer (all charts), all, none, the best five.
  var legend = document.getElementById('gr-legend');
  var count = document.createElement('span');
  var buttons = document.createElement('div');
  buttons.className = 'gr-legend-buttons';
  var items = document.createElement('div');
  items.className = 'gr-legend-items';
  var boxes = {};
  // The fixed-budget offsets and the final values' x axis for the optimizers shown.
  function layout() {
    var visible = names.filter(function (n) { return shown[n]; }), at = {};
    visible.forEach(function (n, i) { at[n] = i; });
    if (charts['fixed-budget']) {
      charts['fixed-budget'].data.datasets.forEach(function (d) {
        if (at[d.optimizer] === undefined) return;
        d.data.forEach(function (p, i) { p.x = i + offset(at[d.optimizer], visible.length); });
      });
    }
    if (charts.final) {
      charts.final.data.datasets.forEach(function (d) {
        if (at[d.optimizer] === undefined) return;
        d.data.forEach(function (p, i) { p.x = at[d.optimizer] + (d.jitter ? d.jitter[i] : 0); });
      });
      finalNames = visible;
      charts.final.options.scales.x.max = Math.max(visible.length, 1) - 0.4;
    }
  }
  function apply() {
    layout();
    Object.keys(charts).forEach(function (id) {
      var chart = charts[id];
      chart.data.datasets.forEach(function (d) { d.hidden = hiddenIn(id, d); });
      chart.update('none');
    });
    var on = 0;
    names.forEach(function (name) {
      boxes[name].checked = shown[name];
      boxes[name].parentNode.classList.toggle('off', !shown[name]);
      on += shown[name] ? 1 : 0;
    });
    count.textContent = on + ' of ' + names.length + ' optimizers shown';
  }
  function button(text, choose) {
    var b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.addEventListener('click', function () {
      // A pinned optimizer stays shown whatever the buttons choose.
      names.forEach(function (name, k) { shown[name] = choose(k) || !!pinned[name]; });
      apply();
    });
    buttons.appendChild(b);
    return b;
  }
  button('all', function () { return true; }).id = 'gr-all';
  button('none', function () { return false; }).id = 'gr-none';
  button('best 5', function (k) { return k < 5; }).id = 'gr-best5';
  buttons.appendChild(count);
  var hint = document.createElement('span');
  hint.className = 'note';
  hint.textContent = ' click a name to show or hide it in every chart; hover a chart for values';
  buttons.appendChild(hint);
  names.forEach(function (name, k) {
    var s = style[name];
    var label = document.createElement('label');
    var box = document.createElement('input');
    box.type = 'checkbox';
    box.value = name;
    box.addEventListener('change', function () {
      shown[name] = box.checked;
      apply();
    });
    boxes[name] = box;
    var svg = '<svg width="26" height="10"><line x1="1" y1="5" x2="25" y2="5" stroke="' +
              s.color + '" stroke-width="2.5" stroke-dasharray="' + s.dash.join(',') +
              '"/>' + markerSvg(s.marker, s.color) + '</svg>';
    label.appendChild(box);
    // The pin: a pinned optimizer stays shown through all, none and best 5 (this campaign's are
    // pinned at first against a reference field).
    var pin = document.createElement('span');
    pin.className = 'gr-pin';
    pin.setAttribute('data-name', name);
    pin.title = 'pin ' + name + ': keep it shown';
    pin.textContent = '\u{1F4CC}';
    pinned[name] = !!mine[name];
    pin.classList.toggle('on', pinned[name]);
    pin.addEventListener('click', function (event) {
      event.preventDefault();
      event.stopPropagation();
      pinned[name] = !pinned[name];
      pin.classList.toggle('on', pinned[name]);
      if (pinned[name]) shown[name] = true;
      apply();
    });
    label.appendChild(pin);
    label.insertAdjacentHTML('beforeend', svg);
    var text = document.createElement('span');
    text.textContent = (k + 1) + '. ' + name;
    label.title = name + ' (rank ' + (k + 1) + ')' + (mine[name] ? ', run in this campaign' : '');
    if (mine[name]) label.classList.add('gr-mine');
    label.appendChild(text);
    items.appendChild(label);
  });
  legend.appendChild(buttons);
  legend.appendChild(items);
  apply();

  window.gaitoptReport = {
    charts: charts,
    style: style,
    shown: function () { return names.filter(function (n) { return shown[n]; }); },
    pinned: function () { return names.filter(function (n) { return pinned[n]; }); },
    setShown: function (name, on) {
      shown[name] = !!on;
      apply();
    }
  };
  root.setAttribute('data-ready', '1');
})();
