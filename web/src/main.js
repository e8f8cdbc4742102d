// Entry point of the papilio report, bundled by esbuild into one script that the HTML inlines.
// The data is the JSON in <script id="papilio-data" type="application/json">.
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { readData, el } from './data.js';
import { buildTrajectories } from './trajectories.js';
import { buildButterfly } from './butterfly.js';
import { buildPlots } from './plots.js';
import { buildTable2, buildFillSummary } from './tables.js';
import { fillColors } from './colors.js';

function legend(data) {
  return el('div', { class: 'legend' }, ...data.fill_methods.map((name, k) =>
    el('span', {}, el('span', { class: 'swatch', style: `background:${fillColors[k]}` }), ' ' + name + ' ')));
}

function section(title, ...children) {
  return el('section', {}, el('h2', {}, title), ...children);
}

function start() {
  const data = readData();
  const app = document.getElementById('app');
  app.append(el('h1', {}, data.title), el('p', { class: 'meta' },
    `${data.n_frames} frames at ${data.rate_hz} Hz (${(data.n_frames / data.rate_hz).toFixed(3)} s); ` +
    `display in millimetres, +Y up (the capture's +Z up).`));
  for (const w of data.warnings || []) app.append(el('p', { class: 'warning' }, w));
  const trajBox = el('div', { class: 'viewport', id: 'trajectories' });
  const flyBox = el('div', { class: 'viewport', id: 'butterfly' });
  const table2 = el('div'), fills = el('div'), plots = el('div', { id: 'plots' });
  app.append(
    section('Trajectories: raw and processed (Figures 1A/B, 7)', legend(data), el('div', {}, trajBox)),
    section('Animated butterfly (Figure 1C)', el('div', {}, flyBox)),
    section('Flight characteristics (Table 2)', table2),
    section('Fill summary (samples per fill method)', fills),
    section('Figures 8-11', plots));
  const trajectories = buildTrajectories(trajBox, data);
  const butterfly = data.rig ? buildButterfly(flyBox, data) : null;
  buildTable2(table2, data);
  buildFillSummary(fills, data);
  const charts = buildPlots(plots, data);
  // A small hook for the browser tests and for scripting the report from the console.
  window.papilio = {
    data,
    views: { trajectories: trajectories.renderer.domElement, butterfly: butterfly && butterfly.view.renderer.domElement },
    frame: () => (butterfly ? butterfly.state.frame : 0),
    play: () => { if (butterfly) { butterfly.state.playing = true; butterfly.state.last = null; } },
    pause: () => { if (butterfly) butterfly.state.playing = false; },
    plots: charts.map((c) => ({ figure: c.figure, title: c.title, points: c.points })),
    ready: true,
  };
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
