// Figure 1 (C): a butterfly driven by the processed motion (the rig papilio computes, the same one
// the .glb and .bvh exports carry), with play/pause, a time scrubber, playback speed and the
// trails of the markers.
import * as THREE from 'three';
import { createViewport } from './scene.js';
import { el, pointAt } from './data.js';
import { markerColor } from './colors.js';

const wingNames = ['forewing_right', 'forewing_left', 'hindwing_right', 'hindwing_left'];
const trailSeconds = 0.1;

function meshOf(spec, color, doubleSided) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(spec.positions, 3));
  g.setIndex(spec.indices);
  g.computeVertexNormals();
  const side = doubleSided ? THREE.DoubleSide : THREE.FrontSide;
  return new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color, roughness: 0.8, side }));
}

function buildModel(rig) {
  const thorax = new THREE.Group();
  thorax.add(meshOf(rig.meshes.body, 0x3a2a1a, false));
  const wings = wingNames.map((name, w) => {
    const node = new THREE.Group();
    node.add(meshOf(rig.meshes[name], w < 2 ? 0x26262e : 0x3b2a2e, true));
    thorax.add(node);
    return node;
  });
  return { thorax, wings };
}

// Rig pose at a fractional frame: positions interpolated linearly, rotations by slerp.
function poseAt(rig, model, f) {
  const n = rig.n_frames;
  const i = Math.max(0, Math.min(n - 1, Math.floor(f)));
  const j = Math.min(n - 1, i + 1), t = Math.min(1, Math.max(0, f - i));
  const p = (k) => new THREE.Vector3(rig.thorax[3 * k], rig.thorax[3 * k + 1], rig.thorax[3 * k + 2]);
  model.thorax.position.copy(p(i).lerp(p(j), t));
  const q = (a, k) => new THREE.Quaternion(a[4 * k], a[4 * k + 1], a[4 * k + 2], a[4 * k + 3]);
  model.thorax.quaternion.copy(q(rig.body_q, i).slerp(q(rig.body_q, j), t));
  wingNames.forEach((name, w) => model.wings[w].quaternion.copy(q(rig.wing_q[name], i).slerp(q(rig.wing_q[name], j), t)));
}

function trailLine(color) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(3 * 2048), 3));
  g.setDrawRange(0, 0);
  return new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
}

// A virtual marker (Figure 1C): a small sphere at the marker's processed position.
function markerSphere(color, radius) {
  return new THREE.Mesh(new THREE.SphereGeometry(radius, 12, 8), new THREE.MeshStandardMaterial({ color }));
}

function placeAt(mesh, xyz, f) {
  const i = Math.floor(f), j = Math.min(i + 1, xyz.length / 3 - 1), t = f - i;
  const a = pointAt(xyz, i), b = pointAt(xyz, j) || a;
  mesh.visible = !!a;
  if (a) mesh.position.set(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t);
}

function updateTrail(line, xyz, frame, length) {
  const attr = line.geometry.getAttribute('position');
  let k = 0;
  for (let i = Math.max(0, frame - length); i <= frame && k < 2048; ++i) {
    const p = pointAt(xyz, i);
    if (p) attr.setXYZ(k++, p[0], p[1], p[2]);
  }
  attr.needsUpdate = true;
  line.geometry.setDrawRange(0, k);
  line.geometry.computeBoundingSphere();
}

function buildControls(state, n, rate) {
  const play = el('button', { type: 'button', id: 'play' }, 'Play');
  const scrub = el('input', { type: 'range', id: 'scrub', min: '0', max: String(n - 1), step: '1', value: '0' });
  const speed = el('select', { id: 'speed' },
    el('option', { value: '1' }, 'real time'), el('option', { value: '0.1' }, '0.1x'), el('option', { value: '0.01' }, '0.01x'));
  speed.value = '0.1';
  const label = el('span', { class: 'frame-label' });
  play.addEventListener('click', () => { state.playing = !state.playing; state.last = null; });
  scrub.addEventListener('input', () => { state.frame = Number(scrub.value); state.playing = false; });
  speed.addEventListener('change', () => { state.speed = Number(speed.value); });
  state.sync = () => {
    play.textContent = state.playing ? 'Pause' : 'Play';
    scrub.value = String(Math.floor(state.frame));
    label.textContent = `frame ${Math.floor(state.frame)} / ${n - 1}, t = ${(state.frame / rate).toFixed(3)} s`;
  };
  return el('div', { class: 'controls' }, play, ' ', scrub, ' speed ', speed, ' ', label);
}

export function buildButterfly(container, data) {
  const rig = data.rig;
  const view = createViewport(container, { background: 0xeef3f8 });
  const model = buildModel(rig);
  view.scene.add(model.thorax);
  const trailFrames = Math.max(2, Math.round(trailSeconds * rig.rate_hz));
  const trails = data.markers.filter((m) => m.role !== 'other').map((m) => {
    const line = trailLine(markerColor(m.role));
    const dot = markerSphere(markerColor(m.role), rig.forewing_span_mm * 0.03);
    view.scene.add(line, dot);
    return { line, dot, xyz: m.processed };
  });
  const span = rig.forewing_span_mm;
  view.camera.near = span / 100;
  view.camera.far = span * 1000;
  const state = { frame: 0, playing: false, speed: 0.1, last: null, sync: () => {} };
  container.parentElement.insertBefore(buildControls(state, rig.n_frames, rig.rate_hz), container);
  const offset = new THREE.Vector3(span * 2.2, span * 1.6, span * 3.0);
  let lastTarget = null;
  view.onFrame = (ms) => {
    if (state.playing) {
      if (state.last !== null) state.frame += ((ms - state.last) / 1000) * rig.rate_hz * state.speed;
      if (state.frame > rig.n_frames - 1) state.frame = 0;
      state.last = ms;
    }
    poseAt(rig, model, state.frame);
    for (const t of trails) {
      updateTrail(t.line, t.xyz, Math.floor(state.frame), trailFrames);
      placeAt(t.dot, t.xyz, state.frame);
    }
    // The camera follows the thorax; orbiting and zooming stay with the user.
    if (!lastTarget) view.camera.position.copy(model.thorax.position).add(offset);
    else view.camera.position.add(model.thorax.position.clone().sub(lastTarget));
    view.controls.target.copy(model.thorax.position);
    lastTarget = model.thorax.position.clone();
    state.sync();
  };
  return { view, state };
}
