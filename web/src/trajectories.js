// Figure 1 (A/B) and Figure 7 style: the thorax and wing trajectories, raw against processed,
// every filled sample drawn as a point coloured by its FillMethod.
import * as THREE from 'three';
import { createViewport, frameBox } from './scene.js';
import { el, pointAt } from './data.js';
import { fillColors, markerColor } from './colors.js';

// Line segments between consecutive present samples (a gap breaks the line).
function segments(xyz, n, color, opacity) {
  const pos = [];
  for (let i = 0; i + 1 < n; ++i) {
    const a = pointAt(xyz, i), b = pointAt(xyz, i + 1);
    if (a && b) pos.push(...a, ...b);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  // depthWrite off: a line drawn later on the same path (processed over raw) stays visible.
  const m = new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: false });
  return new THREE.LineSegments(g, m);
}

// One point per sample that was not measured, coloured by how it was filled.
function filledPoints(marker, n) {
  const pos = [], col = [];
  const c = new THREE.Color();
  for (let i = 0; i < n; ++i) {
    const code = marker.fill[i];
    const p = pointAt(marker.processed, i);
    if (code === 0 || !p) continue;
    c.set(fillColors[code] || '#000000');
    pos.push(...p);
    col.push(c.r, c.g, c.b);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
  return new THREE.Points(g, new THREE.PointsMaterial({ size: 4, sizeAttenuation: false, vertexColors: true }));
}

export function buildTrajectories(container, data) {
  const view = createViewport(container);
  const n = data.n_frames;
  const raw = new THREE.Group(), processed = new THREE.Group(), filled = new THREE.Group();
  for (const m of data.markers) {
    if (m.raw) raw.add(segments(m.raw, n, 0x9a9a9a, 0.8));
    processed.add(segments(m.processed, n, markerColor(m.role), 1));
    filled.add(filledPoints(m, n));
  }
  view.scene.add(raw, processed, filled);
  const box = new THREE.Box3().setFromObject(processed);
  if (!box.isEmpty()) frameBox(view, box);
  if (!box.isEmpty()) {
    // A floor grid of 10 mm squares under the flight.
    const size = box.getSize(new THREE.Vector3());
    const extent = Math.ceil((Math.max(size.x, size.z) * 1.2) / 10) * 10;
    const grid = new THREE.GridHelper(extent, extent / 10, 0xbbbbbb, 0xe2e2e2);
    const c = box.getCenter(new THREE.Vector3());
    grid.position.set(c.x, box.min.y - 5, c.z);
    view.scene.add(grid);
  }
  const toggle = (label, group, checked = true) => {
    const box_ = el('input', { type: 'checkbox' });
    box_.checked = checked;
    box_.addEventListener('change', () => { group.visible = box_.checked; });
    return el('label', {}, box_, ' ' + label);
  };
  const controls = el('div', { class: 'controls' },
    data.markers.some((m) => m.raw) ? toggle('raw (grey)', raw) : '',
    toggle('processed', processed), toggle('filled samples', filled));
  container.parentElement.insertBefore(controls, container);
  return view;
}
