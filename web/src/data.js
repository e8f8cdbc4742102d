// Reads the report's embedded JSON (written by papilio::report::write_html) and gives typed views.
// Positions are +Y up millimetres (the capture's +Z up converted: x, y, z -> x, z, -y); null in a
// JSON array is a missing sample and becomes NaN here.

export function readData(doc = document) {
  const node = doc.getElementById('papilio-data');
  if (!node) throw new Error('papilio report: the embedded data is missing');
  const data = JSON.parse(node.textContent);
  for (const m of data.markers) {
    m.processed = toFloat(m.processed);
    m.raw = m.raw ? toFloat(m.raw) : null;
  }
  if (data.rig) {
    data.rig.thorax = toFloat(data.rig.thorax);
    data.rig.body_q = toFloat(data.rig.body_q);
    for (const k of Object.keys(data.rig.wing_q)) data.rig.wing_q[k] = toFloat(data.rig.wing_q[k]);
  }
  return data;
}

function toFloat(values) {
  const out = new Float64Array(values.length);
  for (let i = 0; i < values.length; ++i) out[i] = values[i] === null ? NaN : values[i];
  return out;
}

// Position of frame i of a flat xyz array, or null when missing.
export function pointAt(xyz, i) {
  const x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
  return Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z) ? [x, y, z] : null;
}

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}
