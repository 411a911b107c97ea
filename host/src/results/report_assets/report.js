/* polywear results report: draws the interactive charts of the page from the JSON in
   <script id="polywear-charts">, wires the iteration check boxes, and records what it
   rendered in attributes of <html> so that a test (or a curious reader) can see from the
   page itself that every chart was drawn and every figure loaded:
     data-report-state  "complete" once every chart and image has reported
     data-report-check  JSON: charts drawn/failed, images loaded/failed, blocked requests
   The page is self-contained: this script, ECharts and the data are inline, the PNG
   figures sit beside the page in figures/. */
(function () {
  'use strict';
  var check = {charts: 0, charts_ok: 0, charts_failed: [], images: 0, images_ok: 0,
               images_failed: [], blocked: [], errors: []};
  var pending = 0;
  var finished = false;
  var root = document.documentElement;

  function publish() {
    // Every resource the page loaded, as the browser saw it: all must be files beside
    // the page or inline data.
    if (window.performance && performance.getEntriesByType) {
      check.resources = performance.getEntriesByType('resource').map(function (r) {
        return r.name;
      });
    }
    root.setAttribute('data-report-check', JSON.stringify(check));
    if (!finished && pending === 0) {
      finished = true;
      root.setAttribute('data-report-state', 'complete');
    }
  }
  window.addEventListener('error', function (e) {
    check.errors.push(String(e.message || e));
    publish();
  });
  // The list of requests the page's policy blocked, kept from the start by the script in
  // <head>.
  if (window.polywearBlocked) check.blocked = window.polywearBlocked;
  document.addEventListener('securitypolicyviolation', function () { publish(); });

  // --- number formatting: what the tooltips show ------------------------------------
  function fmt(v, digits) {
    if (v === null || v === undefined || typeof v !== 'number' || !isFinite(v)) return 'n/a';
    if (v === 0) return '0';
    var a = Math.abs(v);
    if (a >= 1e-3 && a < 1e6) return String(Number(v.toPrecision(digits || 4)));
    return v.toExponential((digits || 4) - 1);
  }
  function esc(s) {
    return String(s).replace(/[&<>"]/g, function (c) {
      return {'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c];
    });
  }

  var palette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b',
                 '#e377c2', '#7f7f7f', '#bcbd22', '#17becf'];

  function axis(a, type) {
    var ax = {type: type || (a && a.log ? 'log' : 'value'), name: (a && a.label) || '',
              nameLocation: 'middle', nameGap: 30, scale: true,
              splitLine: {show: true, lineStyle: {color: '#eee'}}};
    if (a && a.min !== undefined && a.min !== null) ax.min = a.min;
    if (a && a.max !== undefined && a.max !== null) ax.max = a.max;
    if (a && a.interval) ax.interval = a.interval;
    if (a && a.integer) {
      ax.minInterval = 1;
      // The padding beyond the last order is not an order.
      ax.axisLabel = {showMaxLabel: false, showMinLabel: false};
    }
    ax.axisLine = {onZero: false};
    if (ax.type === 'log') {
      ax.axisLabel = {formatter: function (v) { return fmt(v, 2); }};
    }
    return ax;
  }

  // A tooltip of one hovered point: the spec's fields, taken from x, y or an extra
  // per-point value.
  function pointTooltip(spec) {
    return function (p) {
      var s = spec.series[p.seriesIndex];
      var i = p.dataIndex;
      var pt = s.points[i];
      var lines = ['<b>' + esc(s.name) + '</b>'];
      (spec.tooltip || [{label: spec.x.label, from: 'x'}, {label: spec.y.label, from: 'y'}])
          .forEach(function (f) {
            var v = f.from === 'x' ? pt[0] : f.from === 'y' ? pt[1] :
                    (s.extra && s.extra[f.from] ? s.extra[f.from][i] : null);
            lines.push(esc(f.label) + ': ' + (typeof v === 'number' ? fmt(v, 4) : esc(v)) +
                       (f.unit ? ' ' + esc(f.unit) : ''));
          });
      return lines.join('<br>');
    };
  }

  // A colour along a sequence (iterations): dark blue through magenta to orange, every
  // step distinct and readable on white.
  var ramp = [[13, 8, 135], [106, 0, 168], [177, 42, 144], [225, 100, 98], [240, 150, 40]];
  function rampColour(t) {
    var x = Math.max(0, Math.min(1, t)) * (ramp.length - 1);
    var i = Math.min(ramp.length - 2, Math.floor(x)), f = x - i;
    var c = ramp[i].map(function (v, k) { return Math.round(v + f * (ramp[i + 1][k] - v)); });
    return 'rgb(' + c.join(',') + ')';
  }

  function linesOption(spec) {
    var n = spec.series.length;
    var series = spec.series.map(function (s, k) {
      var style = s.style || 'linepoints';
      return {
        name: s.name, type: style === 'points' ? 'scatter' : 'line',
        data: s.points, showSymbol: style !== 'line', symbolSize: style === 'points' ? 8 : 5,
        lineStyle: {width: s.width || 1.5, type: s.dashed ? 'dashed' : 'solid'},
        color: s.color || (spec.gradient ? rampColour(n > 1 ? k / (n - 1) : 0)
                                         : palette[k % palette.length]),
        connectNulls: false,
        emphasis: {focus: 'series'}, animation: false
      };
    });
    if (spec.bands && spec.bands.length) {
      series.push({
        name: spec.band_label || 'band', type: 'line', data: [], silent: true,
        markArea: {silent: true, itemStyle: {color: 'rgba(214, 39, 40, 0.12)'},
                   data: spec.bands.map(function (b) { return [{xAxis: b[0]}, {xAxis: b[1]}]; })}
      });
    }
    if (spec.y_zero_line) {
      series.push({name: '_zero', type: 'line', data: [], silent: true,
                   markLine: {silent: true, symbol: 'none', lineStyle: {color: '#999'},
                              label: {show: false}, data: [{yAxis: 0}]}});
    }
    var names = spec.series.map(function (s) { return s.name; });
    var legendShown = !spec.toggle_group;
    return {
      animation: false,
      title: {text: spec.title || '', left: 'center', textStyle: {fontSize: 14}},
      grid: {left: 70, right: legendShown ? 170 : 30, top: 45, bottom: 55},
      tooltip: {trigger: 'item', formatter: pointTooltip(spec), confine: true},
      legend: {show: legendShown, type: 'scroll', orient: 'vertical', right: 5, top: 40,
               data: names},
      xAxis: axis(spec.x), yAxis: axis(spec.y),
      series: series
    };
  }

  function polarOption(spec) {
    return {
      animation: false,
      title: {text: spec.title || '', left: 'center', textStyle: {fontSize: 14}},
      legend: {bottom: 0, data: spec.series.map(function (s) { return s.name; })},
      polar: {radius: '72%'},
      angleAxis: {type: 'value', min: 0, max: 360, startAngle: 0, clockwise: false,
                  interval: 30, axisLabel: {formatter: '{value}°'}},
      radiusAxis: {type: 'value', min: 0, max: spec.radius_max, axisLabel: {show: false},
                   splitLine: {lineStyle: {color: '#eee'}}},
      tooltip: {trigger: 'item', confine: true, formatter: function (p) {
        return '<b>' + esc(p.seriesName) + '</b><br>angle: ' + fmt(p.data[1], 4) +
               '°<br>radius deviation: ' + fmt(p.data[0] - spec.offset, 4) + ' µm';
      }},
      series: spec.series.map(function (s, k) {
        return {name: s.name, type: 'line', coordinateSystem: 'polar', showSymbol: false,
                data: s.points, color: s.color || palette[k % palette.length],
                lineStyle: {width: 1.5}, animation: false};
      })
    };
  }

  function heatmapOption(spec) {
    var lim = spec.value_limit;
    return {
      animation: false,
      title: {text: spec.title || '', left: 'center', textStyle: {fontSize: 14}},
      grid: {left: 80, right: 110, top: 45, bottom: 60},
      tooltip: {confine: true, formatter: function (p) {
        return esc(spec.x.label) + ': ' + esc(spec.x.values[p.data[0]]) + '<br>' +
               esc(spec.y.label) + ': ' + esc(spec.y.values[p.data[1]]) + '<br>' +
               esc(spec.value_label) + ': ' + fmt(p.data[2], 4);
      }},
      xAxis: {type: 'category', data: spec.x.values, name: spec.x.label,
              nameLocation: 'middle', nameGap: 35, splitArea: {show: false}},
      yAxis: {type: 'category', data: spec.y.values, name: spec.y.label,
              nameLocation: 'middle', nameGap: 50},
      visualMap: {min: -lim, max: lim, calculable: true, orient: 'vertical', right: 10,
                  top: 'center', text: [spec.high_label || '', spec.low_label || ''],
                  inRange: {color: ['#2c7bb6', '#f7f7f7', '#d7191c']}},
      series: [{type: 'heatmap', data: spec.cells, progressive: 0, animation: false,
                emphasis: {itemStyle: {borderColor: '#333', borderWidth: 1}}}]
    };
  }

  // --- the iteration check boxes ----------------------------------------------------
  var groups = {};  // name -> {charts: [chart], names: [series names], selected: {}}

  function applyGroup(g) {
    g.charts.forEach(function (c) { c.setOption({legend: {selected: g.selected}}); });
  }

  function makeToggles(name, container, names, initial) {
    var g = groups[name] = {charts: [], names: names, selected: {}};
    var box = document.createElement('div');
    box.className = 'toggles';
    box.setAttribute('data-toggle-group', name);
    var inputs = [];
    names.forEach(function (n) {
      g.selected[n] = !initial || initial.indexOf(n) >= 0;
      var label = document.createElement('label');
      var input = document.createElement('input');
      input.type = 'checkbox';
      input.checked = g.selected[n];
      input.value = n;
      input.addEventListener('change', function () {
        g.selected[n] = input.checked;
        applyGroup(g);
      });
      inputs.push(input);
      label.appendChild(input);
      label.appendChild(document.createTextNode(' ' + n));
      box.appendChild(label);
    });
    function button(text, pick) {
      var b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.addEventListener('click', function () {
        inputs.forEach(function (input, k) {
          input.checked = pick(k, inputs.length);
          g.selected[input.value] = input.checked;
        });
        applyGroup(g);
      });
      box.appendChild(b);
    }
    button('all', function () { return true; });
    button('none', function () { return false; });
    button('first and last', function (k, n) { return k === 0 || k === n - 1; });
    container.parentNode.insertBefore(box, container);
    return g;
  }

  // --- drawing ----------------------------------------------------------------------
  function draw(div, spec) {
    check.charts++;
    pending++;
    var reported = false;
    function report(ok, why) {
      if (reported) return;
      reported = true;
      pending--;
      div.setAttribute('data-rendered', ok ? 'ok' : 'failed');
      if (ok) check.charts_ok++;
      else check.charts_failed.push((spec.title || spec.kind) + ': ' + why);
      publish();
    }
    try {
      if (typeof echarts === 'undefined') throw new Error('the chart library did not load');
      var option = spec.kind === 'polar' ? polarOption(spec) :
                   spec.kind === 'heatmap' ? heatmapOption(spec) : linesOption(spec);
      var chart = echarts.init(div, null, {renderer: 'canvas'});
      chart.on('finished', function () { report(true); });
      if (spec.toggle_group) {
        var g = groups[spec.toggle_group] ||
                makeToggles(spec.toggle_group, div,
                            spec.series.map(function (s) { return s.name; }), spec.initial);
        g.charts.push(chart);
        option.legend.selected = g.selected;
      }
      chart.setOption(option);
      div.setAttribute('data-series', String(spec.series ? spec.series.length : 1));
      window.addEventListener('resize', function () { chart.resize(); });
    } catch (e) {
      div.textContent = 'This chart could not be drawn: ' + e.message;
      div.className += ' chart-failed';
      report(false, e.message);
    }
  }

  function watchImage(img) {
    check.images++;
    function done(ok) {
      img.setAttribute('data-loaded', ok ? 'true' : 'false');
      img.setAttribute('data-natural-width', String(img.naturalWidth || 0));
      if (ok) check.images_ok++;
      else check.images_failed.push(img.getAttribute('src'));
      pending--;
      publish();
    }
    pending++;
    if (img.complete) {
      done(img.naturalWidth > 0);
    } else {
      img.addEventListener('load', function () { done(img.naturalWidth > 0); });
      img.addEventListener('error', function () {
        var note = document.createElement('p');
        note.className = 'note';
        note.textContent = 'The figure ' + img.getAttribute('src') + ' could not be loaded ' +
                           '(is the page still beside its figures/ folder?).';
        img.parentNode.insertBefore(note, img);
        done(false);
      });
    }
  }

  function start() {
    pending++;  // held until every chart and image below is registered
    var specs = [];
    var data = document.getElementById('polywear-charts');
    try {
      specs = data ? JSON.parse(data.textContent) : [];
    } catch (e) {
      check.errors.push('chart data: ' + e.message);
    }
    Array.prototype.forEach.call(document.querySelectorAll('div.chart[data-chart]'),
                                 function (div) {
                                   var spec = specs[Number(div.getAttribute('data-chart'))];
                                   if (spec) draw(div, spec);
                                 });
    Array.prototype.forEach.call(document.querySelectorAll('img'), watchImage);
    pending--;
    publish();
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
