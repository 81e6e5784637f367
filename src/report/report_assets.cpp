#include "report/report_assets.hpp"

namespace stemsim::report_assets {

const char* const kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; margin-bottom: 0.2em; }
.subtitle { color: #555; margin-top: 0; }
table.results { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
table.results th, table.results td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; }
table.results th { background: #eee; }
tr.pass td { background: #e3f5e1; }
tr.fail td { background: #f9d6d5; }
tr.error td { background: #fbe7c6; }
td.status-pass { color: #1a7f37; font-weight: bold; }
td.status-fail { color: #c0392b; font-weight: bold; }
td.status-error { color: #b35c00; font-weight: bold; }
section { margin-top: 1.5em; }
section h2 { font-size: 1.1em; border-bottom: 1px solid #ccc; }
section.pass h2 { color: #1a7f37; }
section.fail h2 { color: #c0392b; }
section.error h2 { color: #b35c00; }
.plots { display: flex; flex-wrap: wrap; gap: 1em; }
.plot { border: 1px solid #ddd; }
.plot text { font-size: 11px; fill: #333; }
.plot .title { font-size: 12px; font-weight: bold; }
.plot .axis { stroke: #666; stroke-width: 1; }
.plot .grid { stroke: #eee; stroke-width: 1; }
)css";

// Draws every <svg class="plot" data-plot="k"> from REPORT.sections[*].plots in order.
const char* const kScript = R"js(
(function () {
  var data = JSON.parse(document.getElementById('report-data').textContent);
  var NS = 'http://www.w3.org/2000/svg';
  var COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#17becf'];
  function el(name, attrs, parent, text) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  function fmt(v, step) {
    if (v === 0 || (step && Math.abs(v) < 1e-6 * step)) return '0';
    var a = Math.abs(v);
    return (a >= 1e4 || a < 1e-3) ? v.toExponential(2) : String(Number(v.toPrecision(4)));
  }
  function ticks(lo, hi, n) {
    var span = hi - lo, step = Math.pow(10, Math.floor(Math.log10(span / n)));
    var err = span / n / step;
    if (err >= 7.5) step *= 10; else if (err >= 3.5) step *= 5; else if (err >= 1.5) step *= 2;
    var out = [];
    for (var k = Math.ceil(lo / step); k * step <= hi + 1e-9 * span; k++) out.push(k * step);
    out.step = step;
    return out;
  }
  function draw(svg, plot) {
    var W = 460, H = 300, L = 64, R = 12, T = 26, B = 44;
    var xs = [], ys = [], points = 0;
    plot.series.forEach(function (s) {
      for (var i = 0; i < s.x.length; i++) {
        if (s.x[i] === null || s.y[i] === null || !isFinite(s.x[i]) || !isFinite(s.y[i])) continue;
        xs.push(s.x[i]); ys.push(s.y[i]);
      }
    });
    el('text', {x: W / 2, y: 16, 'text-anchor': 'middle', 'class': 'title'}, svg, plot.title);
    if (xs.length === 0) { svg.setAttribute('data-drawn', 'empty'); return 0; }
    var x0 = Math.min.apply(null, xs), x1 = Math.max.apply(null, xs);
    var y0 = Math.min.apply(null, ys), y1 = Math.max.apply(null, ys);
    if (x1 === x0) { x0 -= 0.5 * (Math.abs(x0) || 1); x1 += 0.5 * (Math.abs(x1) || 1); }
    if (y1 === y0) { y0 -= 0.5 * (Math.abs(y0) || 1); y1 += 0.5 * (Math.abs(y1) || 1); }
    var pad = 0.04 * (y1 - y0); y0 -= pad; y1 += pad;
    function px(x) { return L + (x - x0) / (x1 - x0) * (W - L - R); }
    function py(y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); }
    var tx = ticks(x0, x1, 5), ty = ticks(y0, y1, 5);
    tx.forEach(function (t) {
      el('line', {x1: px(t), x2: px(t), y1: T, y2: H - B, 'class': 'grid'}, svg);
      el('text', {x: px(t), y: H - B + 14, 'text-anchor': 'middle'}, svg, fmt(t, tx.step));
    });
    ty.forEach(function (t) {
      el('line', {x1: L, x2: W - R, y1: py(t), y2: py(t), 'class': 'grid'}, svg);
      el('text', {x: L - 4, y: py(t) + 4, 'text-anchor': 'end'}, svg, fmt(t, ty.step));
    });
    el('rect', {x: L, y: T, width: W - L - R, height: H - T - B, fill: 'none', 'class': 'axis'}, svg);
    el('text', {x: (L + W - R) / 2, y: H - 8, 'text-anchor': 'middle'}, svg, plot.x_label || '');
    el('text', {x: 14, y: (T + H - B) / 2, 'text-anchor': 'middle',
                transform: 'rotate(-90 14 ' + (T + H - B) / 2 + ')'}, svg, plot.y_label || '');
    plot.series.forEach(function (s, k) {
      var color = COLORS[k % COLORS.length], pts = [];
      for (var i = 0; i < s.x.length; i++) {
        if (s.x[i] === null || s.y[i] === null || !isFinite(s.x[i]) || !isFinite(s.y[i])) continue;
        pts.push(px(s.x[i]).toFixed(1) + ',' + py(s.y[i]).toFixed(1));
        if (s.points) el('circle', {cx: px(s.x[i]), cy: py(s.y[i]), r: 3, fill: color}, svg);
      }
      points += pts.length;
      el('polyline', {points: pts.join(' '), fill: 'none', stroke: color,
                      'stroke-width': 1.5, 'stroke-dasharray': s.dashed ? '5,3' : ''}, svg);
      el('text', {x: L + 8, y: T + 14 + 13 * k, fill: color}, svg, s.name || '');
    });
    svg.setAttribute('data-drawn', 'true');
    svg.setAttribute('data-points', String(points));
    return 1;
  }
  var svgs = document.querySelectorAll('svg.plot'), drawn = 0;
  var plots = [];
  (data.sections || []).forEach(function (s) { (s.plots || []).forEach(function (p) { plots.push(p); }); });
  for (var i = 0; i < svgs.length; i++) {
    try { drawn += draw(svgs[i], plots[Number(svgs[i].getAttribute('data-plot'))]); }
    catch (e) { svgs[i].setAttribute('data-drawn', 'error: ' + e); }
  }
  document.body.setAttribute('data-plots-total', String(svgs.length));
  document.body.setAttribute('data-plots-drawn', String(drawn));
})();
)js";

}  // namespace stemsim::report_assets
