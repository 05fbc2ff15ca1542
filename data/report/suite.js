// gaitopt suite page: draws the runtime ECDF aggregated over the suite's (problem, target) pairs
// from the page's embedded data (results/suite_page.cpp writes it), one line per optimizer that
// ran on every problem, the suite folder's own drawn thicker. Chart.js' legend hides a line.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('gaitopt-suite-data').textContent);
  var style = window.gaitoptReportStyle;
  var names = data.ecdf.map(function (e) { return e.optimizer; });
  var styles = style.styles(names);
  var datasets = data.ecdf.map(function (e) {
    var s = styles[e.optimizer];
    return {
      label: (e.mine ? '\u2605 ' : '') + e.optimizer,
      data: style.points(data.fractions, e.values),
      borderColor: s.color,
      backgroundColor: s.color,
      borderDash: s.dash,
      borderWidth: e.mine ? 3 : 1.5,
      pointStyle: s.marker,
      pointRadius: 0,
      stepped: 'before',
      fill: false
    };
  });
  var canvas = document.getElementById('suite-ecdf');
  window.gaitoptSuiteChart = new Chart(canvas, {
    type: 'line',
    data: {datasets: datasets},
    options: {
      animation: false,
      maintainAspectRatio: false,
      parsing: false,
      interaction: {mode: 'nearest', intersect: false},
      scales: {
        x: {type: 'logarithmic', min: data.fractions[0], max: 1,
            title: {display: true, text: 'evaluations / budget'}, ticks: {callback: style.tick}},
        y: {min: 0, max: 1, title: {display: true, text: 'share of triples reached'}}
      },
      plugins: {
        legend: {position: 'right', labels: {usePointStyle: true}},
        tooltip: {callbacks: {label: function (c) {
          return c.dataset.label + ': ' + style.fmt(c.parsed.y) + ' at ' + style.fmt(c.parsed.x);
        }}}
      }
    }
  });
  document.body.setAttribute('data-suite-ready', String(datasets.length));
})();
