// The flight's Table 2 row (paper Section 6) and the fill summary (samples per FillMethod, and the
// estimated error of the filled samples: the fill's confidence).
import { el } from './data.js';
import { fillColors } from './colors.js';

export function buildTable2(container, data) {
  const t = data.table2;
  if (!t || !t.columns.length) {
    container.append(el('p', { class: 'note' }, 'No flight characteristics were computed for this capture.'));
    return;
  }
  const head = el('tr', {}, ...t.columns.map((c) => el('th', {}, c)));
  const row = el('tr', {}, ...t.values.map((v) => el('td', {}, v)));
  container.append(el('table', { class: 'table2' }, el('thead', {}, head), el('tbody', {}, row)));
  if (t.note) container.append(el('p', { class: 'note' }, t.note));
}

export function buildFillSummary(container, data) {
  const methods = data.fill_methods;
  const used = methods.map((_, k) => data.markers.some((m) => m.fill_counts[k] > 0));
  const head = el('tr', {}, el('th', {}, 'marker'), el('th', {}, 'role'),
    ...methods.filter((_, k) => used[k]).map((name, k0) => {
      const k = methods.indexOf(name);
      return el('th', {}, el('span', { class: 'swatch', style: `background:${fillColors[k]}` }), ' ' + name);
    }));
  head.append(el('th', { title: 'estimated error of the filled samples: about 68% of true errors lie below each estimate' },
    'est. error median / 68% / max mm'));
  const mm = (v) => (v === null || v === undefined ? '-' : v.toFixed(2));
  const rows = data.markers.map((m) => el('tr', {}, el('td', {}, m.name), el('td', {}, m.role),
    ...methods.map((_, k) => k).filter((k) => used[k]).map((k) => el('td', {}, String(m.fill_counts[k]))),
    el('td', { class: 'confidence' }, m.error_summary && m.error_summary.n > 0
      ? `${mm(m.error_summary.median_mm)} / ${mm(m.error_summary.p68_mm)} / ${mm(m.error_summary.max_mm)}` : '-')));
  container.append(el('table', { class: 'fill' }, el('thead', {}, head), el('tbody', {}, ...rows)));
}
