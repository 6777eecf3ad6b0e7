// leosim report pages: draws the charts and the event-frame viewer from the page's JSON data with
// Chart.js (inlined before this script), and writes what it drew into #leosim-status so that a
// headless browser can check the page: the errors met, and each chart's points per dataset.
(function () {
  'use strict';
  var status = {errors: [], charts: [], viewer: null};
  var statusBox = document.getElementById('leosim-status');
  function publish() { statusBox.textContent = JSON.stringify(status); }
  window.addEventListener('error', function (e) { status.errors.push(String(e.message)); publish(); });
  ['error', 'warn'].forEach(function (level) {
    var original = console[level];
    console[level] = function () {
      status.errors.push(level + ': ' + Array.prototype.join.call(arguments, ' '));
      publish();
      original.apply(console, arguments);
    };
  });
  var data = JSON.parse(document.getElementById('leosim-data').textContent);
  var palette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#7f7f7f'];

  function heatColour(v, lo, hi) {
    if (v === null) return 'rgba(200,200,200,0.6)';
    var f = hi > lo ? Math.min(1, Math.max(0, (v - lo) / (hi - lo))) : 0.5;
    // Dark blue through teal to yellow, readable in print.
    var r = Math.round(68 + f * (253 - 68)), g = Math.round(1 + f * (231 - 1)), b = Math.round(84 + f * (37 - 84));
    return 'rgb(' + r + ',' + g + ',' + b + ')';
  }

  function axis(title, type, labels) {
    var a = {title: {display: true, text: title}, type: type || 'linear'};
    if (labels) {
      a.min = -0.5;
      a.max = labels.length - 0.5;
      a.ticks = {stepSize: 1, callback: function (v) { return Number.isInteger(v) ? labels[v] : ''; }};
    }
    return a;
  }

  function drawChart(spec) {
    var canvas = document.getElementById(spec.id);
    var datasets = spec.series.map(function (s, k) {
      var points = s.y.map(function (y, i) { return {x: s.x[i], y: y}; });
      var d = {label: s.label, data: points, borderColor: s.colour || palette[k % palette.length],
               backgroundColor: s.colour || palette[k % palette.length], spanGaps: false,
               showLine: spec.kind === 'line', pointRadius: spec.kind === 'line' ? 1.5 : 3, borderWidth: 1.5};
      if (spec.kind === 'heat') {
        d.pointStyle = 'rect';
        d.pointRadius = spec.cell_radius_px || 12;
        d.backgroundColor = s.value.map(function (v) { return heatColour(v, spec.value_min, spec.value_max); });
        d.borderColor = 'rgba(0,0,0,0.15)';
        d.data = s.value.map(function (v, i) { return {x: s.x[i], y: s.y[i], v: v}; });
      }
      return d;
    });
    var options = {animation: false, responsive: false, parsing: true,
                   plugins: {title: {display: true, text: spec.title}, legend: {display: spec.kind !== 'heat'}},
                   scales: {x: axis(spec.x_label, spec.x_type, spec.x_categories), y: axis(spec.y_label, spec.y_type, spec.y_categories)}};
    if (spec.kind === 'heat') {
      options.plugins.tooltip = {callbacks: {label: function (c) {
        var v = c.raw.v; return (v === null ? 'no value' : v.toPrecision(4)) + ' ' + (spec.value_unit || '');
      }}};
    }
    if (spec.kind === 'bar') {
      datasets.forEach(function (d) { d.data = d.data.map(function (p) { return p.y; }); });
    }
    var chart = new Chart(canvas.getContext('2d'), {type: spec.kind === 'bar' ? 'bar' : 'scatter',
      data: spec.kind === 'bar' ? {labels: spec.x_categories, datasets: datasets} : {datasets: datasets}, options: options});
    if (spec.kind === 'bar') { chart.options.scales.x = {type: 'category', title: {display: true, text: spec.x_label}}; chart.update(); }
    status.charts.push({id: spec.id, csv: spec.csv || null, skip: spec.csv_skip || null,
                        points: datasets.map(function (d, k) { return chart.getDatasetMeta(k).data.length; }),
                        values: datasets.map(function (d) { return d.data.filter(function (p) {
                          return p !== null && (typeof p === 'number' || (p.y !== null && p.y !== undefined)); }).length; }),
                        drawn: !!chart.chartArea});
  }

  function ellipsePath(ctx, e, scale) {
    ctx.beginPath();
    ctx.ellipse((e[0] + 0.5) * scale, (e[1] + 0.5) * scale, e[2] * scale, e[3] * scale, e[4] * Math.PI / 180, 0, 2 * Math.PI);
    ctx.stroke();
  }

  function startViewer(v) {
    var slider = document.getElementById('viewer-slider'), label = document.getElementById('viewer-time');
    var events = document.getElementById('viewer-events'), aps = document.getElementById('viewer-aps');
    var ctx = events.getContext('2d'), apsCtx = aps.getContext('2d');
    var images = v.frames.map(function (f) { var im = new Image(); im.src = f.events; return im; });
    var apsImages = v.aps.map(function (src) { var im = new Image(); im.src = src; return im; });
    var scale = v.scale;
    function show(k) {
      var f = v.frames[k];
      ctx.fillStyle = '#000';
      ctx.fillRect(0, 0, events.width, events.height);
      ctx.imageSmoothingEnabled = false;
      if (images[k].complete) ctx.drawImage(images[k], 0, 0, events.width, events.height);
      ctx.lineWidth = 1.5;
      if (f.truth) { ctx.strokeStyle = '#ff3030'; ellipsePath(ctx, f.truth, scale); }
      if (f.found) { ctx.strokeStyle = '#30e030'; ellipsePath(ctx, f.found, scale); }
      apsCtx.fillStyle = '#222';
      apsCtx.fillRect(0, 0, aps.width, aps.height);
      if (f.aps >= 0 && apsImages[f.aps].complete) apsCtx.drawImage(apsImages[f.aps], 0, 0, aps.width, aps.height);
      label.textContent = 't = ' + f.t_start_s.toFixed(3) + '–' + f.t_end_s.toFixed(3) + ' s, ' + f.count + ' events' +
        (f.aps >= 0 ? ', APS frame ' + v.aps_names[f.aps] : ', no APS frame');
    }
    slider.max = v.frames.length - 1;
    slider.addEventListener('input', function () { show(Number(slider.value)); });
    var pending = images.length + apsImages.length;
    function loaded() { if (--pending === 0) { show(Number(slider.value)); } }
    images.concat(apsImages).forEach(function (im) {
      if (im.complete) loaded(); else { im.onload = loaded; im.onerror = function () { status.errors.push('image failed'); publish(); }; }
    });
    show(0);
    status.viewer = {frames: v.frames.length, aps_frames: v.aps.length};
  }

  try {
    (data.charts || []).forEach(drawChart);
    if (data.viewer) startViewer(data.viewer);
  } catch (e) {
    status.errors.push(String(e && e.stack || e));
  }
  status.done = true;
  publish();
})();
