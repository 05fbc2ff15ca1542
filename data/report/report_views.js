// gaitopt report page: the views chosen in the page (after report.js). From the runs' best-so-far
// traces the plot data holds (run_traces: [evaluation, value] at each change) it computes what
// IOHanalyzer shows at a value the reader chooses: ERT, success rate and runtime distribution at
// any target, the ECDF over a chosen target set, the distribution and ranking at any budget,
// per-run curves; from the pairwise tests (pairwise: stats.csv's rows) a p-value matrix and a
// control chosen in the page; and downloads: every table as CSV, every chart as PNG and SVG.
(function () {
  'use strict';
  var report = window.gaitoptReport;
  if (!report) return;
  var data = JSON.parse(document.getElementById('gaitopt-report-data').textContent);
  var kit = window.gaitoptReportStyle, fmt = kit.fmt;
  var optimizers = data.optimizers, names = optimizers.map(function (o) { return o.name; });
  var maximize = data.maximize;
  var campaign = (document.title.replace(/^gaitopt campaign /, '') || 'campaign')
                     .replace(/[^A-Za-z0-9_.-]+/g, '_');

  function reaches(v, t) { return v !== null && (maximize ? v >= t : v <= t); }
  // The first evaluation at which a run's best-so-far reached t (0: never).
  function firstHit(run, t) {
    for (var i = 0; i < run.best.length; ++i)
      if (reaches(run.best[i][1], t)) return run.best[i][0];
    return 0;
  }
  // A run's best-so-far after `at` evaluations (null before its first feasible point).
  function valueAt(run, at) {
    var v = null;
    for (var i = 0; i < run.best.length && run.best[i][0] <= at; ++i) v = run.best[i][1];
    return v;
  }
  // Quantile q of sorted values (linear interpolation between order statistics, as the library).
  function quantile(sorted, q) {
    if (!sorted.length) return null;
    var h = (sorted.length - 1) * q, lo = Math.floor(h), hi = Math.ceil(h);
    if (lo === hi || sorted[lo] === sorted[hi]) return sorted[lo];
    if (!isFinite(sorted[hi])) return sorted[hi];
    return sorted[lo] + (h - lo) * (sorted[hi] - sorted[lo]);
  }
  // Values in cost terms (lower is better): a missing value counts as the worst.
  function cost(v) { return v === null ? Infinity : (maximize ? -v : v); }
  function fromCost(c) { return isFinite(c) ? (maximize ? -c : c) : null; }

  // The statistics at a target: runs, successes, ERT (COCO: the evaluations of all runs until
  // success or their end, per success) and the runtime distribution of the successful runs.
  function atTarget(o, t) {
    var hits = [], spent = 0;
    o.run_traces.forEach(function (run) {
      var h = firstHit(run, t);
      if (h > 0) { hits.push(h); spent += h; } else { spent += run.evaluations; }
    });
    hits.sort(function (a, b) { return a - b; });
    return {runs: o.run_traces.length, successes: hits.length,
            ert: hits.length ? spent / hits.length : null, hits: hits};
  }
  // The distribution of best-so-far values at a budget (in cost order, missing as the worst).
  function atBudget(o, at) {
    var costs = o.run_traces.map(function (run) { return cost(valueAt(run, at)); });
    costs.sort(function (a, b) { return a - b; });
    return {runs: costs.length, costs: costs,
            values: o.run_traces.map(function (run) { return valueAt(run, at); })};
  }

  // A section with a number box and a slider that drive one another.
  function section(id, title, note) {
    var s = document.createElement('section');
    s.id = id;
    s.innerHTML = '<h2>' + title + '</h2><p class="note">' + note + '</p>';
    var anchor = document.getElementById('control-section');
    anchor.parentNode.insertBefore(s, anchor);
    return s;
  }
  function chooser(holder, label, min, max, step, value, onChange) {
    var p = document.createElement('p');
    p.className = 'gr-chooser';
    var box = document.createElement('input'), slider = document.createElement('input');
    box.type = 'number';
    slider.type = 'range';
    [box, slider].forEach(function (e) {
      e.min = min; e.max = max; e.step = step; e.value = value;
    });
    box.className = 'gr-value';
    slider.className = 'gr-slider';
    p.appendChild(document.createTextNode(label + ' '));
    p.appendChild(box);
    p.appendChild(slider);
    holder.appendChild(p);
    box.addEventListener('change', function () { slider.value = box.value; onChange(+box.value); });
    slider.addEventListener('input', function () { box.value = slider.value; onChange(+slider.value); });
    return box;
  }
  function table(holder, id, head) {
    var wrap = document.createElement('div');
    wrap.className = 'wide';
    var t = document.createElement('table');
    t.id = id;
    t.innerHTML = '<thead><tr>' + head.map(function (h, i) {
      return '<th' + (i === 0 || h === 'optimizer' ? ' class="optimizer"' : '') + '>' + h + '</th>';
    }).join('') + '</tr></thead><tbody></tbody>';
    wrap.appendChild(t);
    holder.appendChild(wrap);
    return t;
  }
  function fill(t, rows) {
    t.tBodies[0].innerHTML = rows.map(function (row) {
      return '<tr>' + row.map(function (cell, i) {
        var name = names.indexOf(String(cell)) >= 0 && i <= 1;
        return '<td' + (name ? ' class="optimizer"' : '') + '>' + cell + '</td>';
      }).join('') + '</tr>';
    }).join('');
    markMine();
  }
  function mine(name) {
    return optimizers.some(function (o) { return o.name === name && o.mine; });
  }
  function markMine() {
    document.querySelectorAll('td, th').forEach(function (cell) {
      if (mine(cell.textContent.trim())) cell.classList.add('gr-mine');
    });
  }

  // The observed range of final values, for the target slider.
  var finals = [];
  optimizers.forEach(function (o) {
    o.run_traces.forEach(function (run) {
      if (run.best.length) finals.push(run.best[run.best.length - 1][1]);
      if (run.best.length) finals.push(run.best[0][1]);
    });
  });
  var lo = Math.min.apply(null, finals), hi = Math.max.apply(null, finals);
  if (!finals.length) { lo = 0; hi = 1; }
  var step = (hi - lo) > 0 ? Number(((hi - lo) / 200).toPrecision(2)) : 1;

  // Fixed target, chosen.
  var targetSection = section('target-section', 'At a target you choose',
      'ERT, success rate and the runtime distribution of the runs that reached the target ' +
      '(the first evaluation at which their best feasible value did), computed here from each ' +
      'run\'s best-so-far trace; the same numbers as gaitopt summarize --targets gives. Type a ' +
      'value or drag the slider over the observed range.');
  var targetTable = table(targetSection, 'gr-target-table',
      ['optimizer', 'runs', 'successes', 'success rate', 'ERT', 'min', 'q25', 'median', 'q75',
       'max']);
  function showTarget(t) {
    fill(targetTable, optimizers.map(function (o) {
      var r = atTarget(o, t);
      return [o.name, r.runs, r.successes, fmt(r.successes / r.runs), fmt(r.ert),
              fmt(r.hits[0]), fmt(quantile(r.hits, 0.25)), fmt(quantile(r.hits, 0.5)),
              fmt(quantile(r.hits, 0.75)), fmt(r.hits[r.hits.length - 1])];
    }));
    targetTable.setAttribute('data-target', String(t));
  }
  var initialTarget = data.targets && data.targets.length ? data.targets[0]
                                                          : Number(((lo + hi) / 2).toPrecision(3));
  var targetBox = chooser(targetSection, 'target', lo, hi, step, initialTarget, showTarget);
  showTarget(initialTarget);

  // The ECDF over a chosen target set.
  var setP = document.createElement('p');
  setP.className = 'gr-chooser';
  setP.innerHTML = 'ECDF over the targets <input type="text" class="gr-target-set" size="40"> ' +
                   '(a,b,...: the fraction of (run, target) pairs reached by each evaluation)';
  targetSection.appendChild(setP);
  var setBox = setP.querySelector('input');
  setBox.value = (data.targets || []).map(function (t) { return String(t); }).join(',');
  var canvasHolder = document.createElement('div');
  canvasHolder.className = 'gr-chart';
  canvasHolder.innerHTML = '<div class="gr-controls" data-for="target-ecdf"></div>' +
                           '<div class="gr-canvas"><canvas id="gr-target-ecdf"></canvas></div>';
  targetSection.appendChild(canvasHolder);
  var ecdfChart = null;
  function ecdfData(targets) {
    return optimizers.map(function (o) {
      var s = report.style[o.name];
      var pts = data.checkpoints.map(function (at) {
        var reached = 0, pairs = 0;
        o.run_traces.forEach(function (run) {
          targets.forEach(function (t) {
            ++pairs;
            var h = firstHit(run, t);
            if (h > 0 && h <= at) ++reached;
          });
        });
        return {x: at, y: pairs ? reached / pairs : null};
      });
      return {label: o.name, optimizer: o.name, borderColor: s.color, backgroundColor: s.color,
              borderDash: s.dash, borderWidth: 1.6, pointRadius: 0, stepped: 'after', data: pts,
              hidden: report.shown().indexOf(o.name) < 0};
    });
  }
  function showSet() {
    var targets = setBox.value.split(',').map(Number).filter(function (v) {
      return setBox.value.trim() !== '' && isFinite(v);
    });
    var sets = ecdfData(targets);
    if (!ecdfChart) {
      ecdfChart = new Chart(document.getElementById('gr-target-ecdf').getContext('2d'), {
        type: 'line', data: {datasets: sets},
        options: {animation: false, responsive: true, maintainAspectRatio: false,
                  interaction: {mode: 'index', intersect: false},
                  plugins: {legend: {display: false}},
                  scales: {x: {type: data.budget >= 50 ? 'logarithmic' : 'linear',
                               title: {display: true, text: 'evaluations'},
                               ticks: {callback: kit.tick}},
                           y: {min: 0, max: 1, title: {display: true, text: 'share of pairs'}}}}});
      report.charts['target-ecdf'] = ecdfChart;
    } else {
      ecdfChart.data.datasets = sets;
      ecdfChart.update('none');
    }
    ecdfChart.canvas.setAttribute('data-targets', targets.join(','));
  }
  setBox.addEventListener('change', showSet);
  showSet();

  // Fixed budget, chosen.
  var budgetSection = section('budget-section', 'At a budget you choose',
      'Each optimizer\'s best feasible values after the chosen number of evaluations (a run ' +
      'without a feasible point yet counts as the worst), ranked by their median there.');
  var budgetTable = table(budgetSection, 'gr-budget-table',
      ['rank', 'optimizer', 'runs', 'median', 'q25', 'q75', 'best', 'worst']);
  function showBudget(at) {
    var rows = optimizers.map(function (o) {
      var c = atBudget(o, at).costs;
      return {name: o.name, runs: c.length, costs: c, median: quantile(c, 0.5)};
    });
    // Best median first (a median that is not a number, last); ties keep the page's order.
    rows.sort(function (a, b) {
      var x = isNaN(a.median) ? Infinity : a.median, y = isNaN(b.median) ? Infinity : b.median;
      return x === y ? 0 : x < y ? -1 : 1;
    });
    function shown(c) { return fmt(fromCost(c)); }
    fill(budgetTable, rows.map(function (r, k) {
      var c = r.costs;
      return [k + 1, r.name, r.runs, shown(r.median), shown(quantile(c, 0.25)),
              shown(quantile(c, 0.75)), shown(c[0]), shown(c[c.length - 1])];
    }));
    budgetTable.setAttribute('data-budget', String(at));
  }
  chooser(budgetSection, 'evaluations', 1, data.budget, 1, data.budget, showBudget);
  showBudget(data.budget);

  // Per-run curves beside the median on the convergence chart.
  (function () {
    var chart = report.charts.convergence;
    var holder = document.querySelector('.gr-controls[data-for="convergence"]');
    if (!chart || !holder) return;
    var label = document.createElement('label');
    label.innerHTML = '<input type="checkbox" class="gr-runs"> per-run curves';
    holder.appendChild(label);
    var box = label.querySelector('input');
    box.addEventListener('change', function () {
      chart.data.datasets = chart.data.datasets.filter(function (d) { return !d.perRun; });
      if (box.checked) {
        optimizers.forEach(function (o) {
          var s = report.style[o.name];
          o.run_traces.forEach(function (run) {
            var pts = run.best.map(function (c) { return {x: c[0], y: c[1]}; });
            if (pts.length) pts.push({x: run.evaluations, y: pts[pts.length - 1].y});
            chart.data.datasets.push({label: o.name + ' seed ' + run.seed, optimizer: o.name,
                                      perRun: true, band: true, borderColor: s.band.replace(
                                          /0\.13\)$/, '0.45)'), borderWidth: 0.8, pointRadius: 0,
                                      stepped: 'after', data: pts,
                                      hidden: report.shown().indexOf(o.name) < 0});
          });
        });
      }
      chart.update('none');
    });
  })();

  // The p-value matrix: Holm-corrected p of every pair (stats.csv), coloured by which side wins.
  var pairs = data.pairwise || [];
  function pairOf(a, b) {
    for (var i = 0; i < pairs.length; ++i) {
      if (pairs[i].a === a && pairs[i].b === b) return {p: pairs[i].p, holm: pairs[i].holm_p, a12: pairs[i].a12};
      if (pairs[i].a === b && pairs[i].b === a)
        return {p: pairs[i].p, holm: pairs[i].holm_p, a12: 1 - pairs[i].a12};
    }
    return null;
  }
  var matrixSection = section('pvalue-section', 'P-value matrix',
      'Holm-corrected p of the two-sided Mann-Whitney U test of each pair on the ' +
      (data.pairwise_value || 'final value') + ' (stats.csv\'s p_holm), row against column: ' +
      'green where the row wins (A12 > 0.5, the probability that a run of the row beats a run ' +
      'of the column), red where it loses, stronger the smaller p; A12 in the tooltip.');
  var matrix = table(matrixSection, 'gr-pmatrix', ['optimizer'].concat(names));
  matrix.tBodies[0].innerHTML = names.map(function (a) {
    return '<tr><td class="optimizer">' + a + '</td>' + names.map(function (b) {
      if (a === b) return '<td class="gr-diag">-</td>';
      var s = pairOf(a, b);
      if (!s) return '<td>-</td>';
      var strength = s.holm < 0.05 ? 0.55 : s.holm < 0.2 ? 0.25 : 0.08;
      var colour = s.a12 > 0.5 ? 'rgba(44,160,44,' + strength + ')'
                 : s.a12 < 0.5 ? 'rgba(214,39,40,' + strength + ')' : 'transparent';
      return '<td style="background:' + colour + '" title="' + a + ' vs ' + b + ': Holm p ' +
             fmt(s.holm) + ', p ' + fmt(s.p) + ', A12 ' + fmt(s.a12) + '" data-holm="' + s.holm +
             '">' + fmt(s.holm) + '</td>';
    }).join('') + '</tr>';
  }).join('');

  // A control chosen in the page: its k - 1 pairs, Holm recomputed over them.
  var controlSection = section('control-choice', 'Any optimizer as the control',
      'The chosen control against each other optimizer: the raw p of each pair, Holm-corrected ' +
      'over these k - 1 pairs only (as gaitopt summarize --control computes), and A12 of the ' +
      'control.');
  var select = document.createElement('select');
  select.id = 'gr-control-select';
  select.innerHTML = names.map(function (n) { return '<option>' + n + '</option>'; }).join('');
  var sp = document.createElement('p');
  sp.className = 'gr-chooser';
  sp.appendChild(document.createTextNode('control '));
  sp.appendChild(select);
  controlSection.appendChild(sp);
  var controlTable = table(controlSection, 'gr-control-table',
      ['optimizer', 'p', 'Holm p', 'A12 (control)', 'verdict']);
  function holm(ps) {
    var order = ps.map(function (p, i) { return i; }).sort(function (a, b) { return ps[a] - ps[b]; });
    var adjusted = new Array(ps.length), running = 0;
    order.forEach(function (i, rank) {
      running = Math.max(running, Math.min(1, (ps.length - rank) * ps[i]));
      adjusted[i] = running;
    });
    return adjusted;
  }
  function showControl() {
    var control = select.value;
    var others = names.filter(function (n) { return n !== control && pairOf(control, n); });
    var stats = others.map(function (n) { return pairOf(control, n); });
    var adjusted = holm(stats.map(function (s) { return s.p; }));
    fill(controlTable, others.map(function (n, i) {
      var s = stats[i];
      var verdict = adjusted[i] < 0.05 ? (s.a12 > 0.5 ? 'control better' : 'control worse')
                                       : 'not significant';
      return [n, fmt(s.p), fmt(adjusted[i]), fmt(s.a12), verdict];
    }));
    controlTable.setAttribute('data-control', control);
  }
  select.addEventListener('change', showControl);
  showControl();

  // Downloads: every table as CSV, every chart as PNG and SVG, named after the campaign.
  function download(name, type, text) {
    var a = document.createElement('a');
    a.href = type === 'png' ? text : URL.createObjectURL(new Blob([text], {type: type}));
    a.download = campaign + '-' + name;
    document.body.appendChild(a);
    a.click();
    a.remove();
  }
  function csvOf(t) {
    return Array.from(t.rows).map(function (row) {
      return Array.from(row.cells).map(function (cell) {
        var text = cell.innerText.trim();
        return /[",\n]/.test(text) ? '"' + text.replace(/"/g, '""') + '"' : text;
      }).join(',');
    }).join('\n') + '\n';
  }
  function svgOf(chart) {
    var w = chart.width, h = chart.height, parts = [];
    parts.push('<svg xmlns="http://www.w3.org/2000/svg" width="' + w + '" height="' + h + '">');
    parts.push('<rect width="100%" height="100%" fill="white"/>');
    var area = chart.chartArea;
    parts.push('<rect x="' + area.left + '" y="' + area.top + '" width="' + (area.right - area.left) +
               '" height="' + (area.bottom - area.top) + '" fill="none" stroke="#999"/>');
    chart.data.datasets.forEach(function (d, i) {
      if (d.hidden || d.band) return;
      var meta = chart.getDatasetMeta(i), pts = [];
      meta.data.forEach(function (el) {
        if (el && isFinite(el.x) && isFinite(el.y) && !el.skip) pts.push(el.x.toFixed(1) + ',' + el.y.toFixed(1));
      });
      if (!pts.length) return;
      parts.push('<polyline fill="none" stroke="' + d.borderColor + '" stroke-width="1.5"' +
                 (d.borderDash && d.borderDash.length ? ' stroke-dasharray="' + d.borderDash.join(',') + '"' : '') +
                 ' points="' + pts.join(' ') + '"><title>' + d.label + '</title></polyline>');
    });
    ['x', 'y'].forEach(function (axis) {
      var scale = chart.scales[axis];
      if (!scale) return;
      scale.ticks.forEach(function (t, k) {
        var pos = scale.getPixelForTick(k), label = scale.getLabelForValue(t.value);
        parts.push(axis === 'x' ? '<text x="' + pos.toFixed(1) + '" y="' + (area.bottom + 14) +
                                      '" font-size="10" text-anchor="middle">' + label + '</text>'
                                : '<text x="' + (area.left - 4) + '" y="' + pos.toFixed(1) +
                                      '" font-size="10" text-anchor="end">' + label + '</text>');
      });
    });
    parts.push('</svg>');
    return parts.join('\n');
  }
  document.querySelectorAll('table').forEach(function (t, k) {
    var id = t.id || 'table-' + (k + 1);
    var b = document.createElement('button');
    b.type = 'button';
    b.className = 'gr-download gr-csv';
    b.textContent = 'CSV';
    b.title = 'download this table as ' + campaign + '-' + id + '.csv';
    b.addEventListener('click', function () { download(id + '.csv', 'text/csv', csvOf(t)); });
    t.parentNode.insertBefore(b, t.nextSibling);
  });
  Object.keys(report.charts).forEach(function (id) {
    var holder = document.querySelector('.gr-controls[data-for="' + id + '"]');
    if (!holder) return;
    [['PNG', function () { download(id + '.png', 'png', report.charts[id].toBase64Image()); }],
     ['SVG', function () { download(id + '.svg', 'image/svg+xml', svgOf(report.charts[id])); }]]
        .forEach(function (pair) {
          var b = document.createElement('button');
          b.type = 'button';
          b.className = 'gr-download gr-' + pair[0].toLowerCase();
          b.textContent = pair[0];
          b.addEventListener('click', pair[1]);
          holder.appendChild(b);
        });
  });
  markMine();

  report.views = {atTarget: atTarget, atBudget: atBudget, csvOf: csvOf, svgOf: svgOf,
                  showTarget: showTarget, showBudget: showBudget, holm: holm};
  void targetBox;
  document.getElementById('gaitopt-report').setAttribute('data-views', 'ready');
})();
