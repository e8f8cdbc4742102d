// Figures 8-11 as uPlot charts: one chart per panel of each figure papilio computed
// (trajectories, velocity, undulation, flapping, euler, spectrum). Peaks are marked and labelled.
import uPlot from 'uplot';
import { el } from './data.js';

const palette = ['#d62728', '#1f77b4', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#17becf'];

// Draws a dot and a label at each peak of the panel.
function peakPlugin(peaks) {
  return {
    hooks: {
      draw: (u) => {
        const ctx = u.ctx;
        ctx.save();
        ctx.font = `${Math.round(11 * devicePixelRatio)}px sans-serif`;
        ctx.fillStyle = '#000';
        for (const p of peaks) {
          const x = u.valToPos(p.x, 'x', true), y = u.valToPos(p.y, 'y', true);
          ctx.beginPath();
          ctx.arc(x, y, 4 * devicePixelRatio, 0, 2 * Math.PI);
          ctx.fill();
          ctx.fillText(p.label, x + 6 * devicePixelRatio, y - 6 * devicePixelRatio);
        }
        ctx.restore();
      },
    },
  };
}

function chart(panel, width) {
  const data = [panel.x, ...panel.series.map((s) => s.values.map((v) => (v === null ? null : v)))];
  const series = [{ label: panel.x_label }, ...panel.series.map((s, k) => ({
    label: s.name,
    stroke: s.color || palette[k % palette.length],
    width: 1.5,
    dash: s.dashed ? [6, 4] : undefined,
    spanGaps: false,
  }))];
  const opts = {
    title: panel.title,
    width,
    height: 260,
    series,
    scales: { x: { time: false } },
    axes: [{ label: panel.x_label }, { label: panel.y_label, size: 60 }],
    plugins: panel.peaks && panel.peaks.length ? [peakPlugin(panel.peaks)] : [],
  };
  const holder = el('div', { class: 'plot', 'data-panel': panel.id || panel.title });
  const u = new uPlot(opts, data, holder);
  return { holder, u, panel };
}

function finiteCount(panel) {
  let n = 0;
  for (const s of panel.series) for (const v of s.values) if (v !== null && Number.isFinite(v)) ++n;
  return n;
}

export function buildPlots(container, data) {
  const charts = [];
  const width = Math.max(320, Math.min(900, container.clientWidth || 900));
  for (const fig of data.figures || []) {
    const section = el('section', { class: 'figure', id: `figure-${fig.id}` }, el('h3', {}, fig.title));
    for (const panel of fig.panels) {
      const c = chart(panel, width);
      section.append(c.holder);
      charts.push({ figure: fig.id, title: panel.title, points: finiteCount(panel), u: c.u });
    }
    if (fig.note) section.append(el('p', { class: 'note' }, fig.note));
    container.append(section);
  }
  return charts;
}
