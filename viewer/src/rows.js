// The list of constraint rows, worst first (sipline sorted them: verdict, then margin relative to
// the bounds): verdict, name, a sparkline of the value with its bounds and the certified
// enclosure per interval, the margin. A click selects the row and jumps to its worst instant.
import { el, fmt, STATUS_COLOR, valueAt } from './util.js';

// Sparkline: the enclosures per interval as boxes coloured by verdict, the value as a line,
// the bounds when they are near the curve.
function sparkline(data, row, canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || 150, h = canvas.clientHeight || 28;
  canvas.width = w * dpr;
  canvas.height = h * dpr;
  const g = canvas.getContext('2d');
  g.scale(dpr, dpr);
  const T = data.duration;
  let lo = Infinity, hi = -Infinity;
  const grow = (v) => {
    if (Number.isFinite(v)) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
  };
  (row.values || []).forEach(grow);
  for (const e of row.entries) e.enclosure.forEach(grow);
  const span = Math.max(hi - lo, 1e-12);
  const [blo, bhi] = row.bounds;
  const near = (b) => Number.isFinite(b) && b > lo - 0.6 * span && b < hi + 0.6 * span;
  if (near(blo)) grow(blo);
  if (near(bhi)) grow(bhi);
  if (!(hi > lo)) {
    hi = lo + 1;
    lo -= 1;
  }
  const pad = 0.08 * (hi - lo);
  const X = (t) => (t / T) * w;
  const Y = (v) => h - ((v - (lo - pad)) / (hi - lo + 2 * pad)) * h;
  for (const e of row.entries) {
    if (e.interval < 0 && !(row.at >= 0)) {
      g.fillStyle = `${STATUS_COLOR[e.status]}22`;
      g.fillRect(0, Y(e.enclosure[1]), w, Math.max(1, Y(e.enclosure[0]) - Y(e.enclosure[1])));
      continue;
    }
    const x0 = X(e.t[0]), x1 = row.at >= 0 ? x0 + 2 : X(e.t[1]);
    g.fillStyle = `${STATUS_COLOR[e.status]}55`;
    g.fillRect(row.at >= 0 ? x0 - 2 : x0, Y(e.enclosure[1]), Math.max(2, x1 - x0), Math.max(1, Y(e.enclosure[0]) - Y(e.enclosure[1])));
  }
  g.strokeStyle = '#8a94a3';
  g.setLineDash([3, 2]);
  for (const b of [blo, bhi]) {
    if (!near(b)) continue;
    g.beginPath();
    g.moveTo(0, Y(b));
    g.lineTo(w, Y(b));
    g.stroke();
  }
  g.setLineDash([]);
  if (row.values) {
    g.strokeStyle = '#1f2d3d';
    g.lineWidth = 1.2;
    g.beginPath();
    // A new stroke after each gap: the row is not evaluated there (NaN: outside its phase).
    let drawing = false;
    row.values.forEach((v, k) => {
      if (!Number.isFinite(v)) {
        drawing = false;
        return;
      }
      if (drawing) g.lineTo(X(data.times[k]), Y(v));
      else g.moveTo(X(data.times[k]), Y(v));
      drawing = true;
    });
    g.stroke();
  }
  return { X, Y };
}

export function initRows(data, state, container) {
  const counts = { all: data.rows.length, violated: 0, undecided: 0, proven: 0 };
  for (const r of data.rows) counts[r.status] += 1;
  document.getElementById('rows-title').textContent =
    `Constraint rows — ${data.rows.length}, worst first (certificate: ${data.certificate.entries} checks)`;
  const filter = document.getElementById('rows-filter');
  // Filters: by verdict, and by a part of the name.
  let verdict = 'all';
  const search = el('input', { id: 'rows-search', type: 'search', placeholder: 'filter names…' });
  const apply = () => {
    const text = search.value.trim().toLowerCase();
    for (const item of items) {
      const show = (verdict === 'all' || item.row.status === verdict) && (!text || item.row.name.toLowerCase().includes(text));
      item.node.style.display = show ? '' : 'none';
    }
  };
  const buttons = ['all', 'violated', 'undecided', 'proven'].map((k) => {
    const b = el('button', { class: `filter filter-${k}`, 'data-filter': k }, `${k} ${counts[k]}`);
    b.addEventListener('click', () => {
      verdict = k;
      for (const x of buttons) x.classList.toggle('active', x === b);
      apply();
    });
    return b;
  });
  buttons[0].classList.add('active');
  search.addEventListener('input', apply);
  filter.append(...buttons, search);

  const items = data.rows.map((row) => {
    const canvas = el('canvas', { class: 'spark' });
    const cursor = el('div', { class: 'spark-cursor' });
    const value = el('span', { class: 'row-value' });
    const nWorse = row.entries.filter((e) => e.status !== 'proven').length;
    const node = el('div', { class: `row status-${row.status}`, 'data-status': row.status, 'data-name': row.name,
      title: `${row.name}: ${row.status}; bounds [${fmt(row.bounds[0])}, ${fmt(row.bounds[1])}] ${row.unit}; ` +
        `worst margin ${fmt(row.margin)} at t = ${fmt(row.worst_t, 4)} s (click: select and jump there)` },
    el('span', { class: 'dot', style: `background:${STATUS_COLOR[row.status]}` }),
    el('div', { class: 'row-main' },
      el('div', { class: 'row-name' }, row.name),
      el('div', { class: 'row-meta' },
        el('span', { class: `verdict v-${row.status}` }, row.status),
        nWorse ? ` ${nWorse}/${row.entries.length} checks` : ` ${row.entries.length} checks`,
        ` · margin ${fmt(row.margin, 3)} ${row.unit}`)),
    el('div', { class: 'spark-wrap' }, canvas, cursor),
    value);
    node.addEventListener('click', () => state.select(row));
    container.append(node);
    return { row, node, canvas, cursor, value };
  });
  // Sparklines once laid out.
  requestAnimationFrame(() => {
    for (const it of items) it.geom = sparkline(data, it.row, it.canvas);
    state.setTime(state.time);
  });
  state.onSelect.push((row) => {
    for (const it of items) {
      it.node.classList.toggle('selected', it.row === row);
      if (it.row === row && it.node.offsetParent) it.node.scrollIntoView({ block: 'nearest' });
    }
  });
  state.onTime.push((t) => {
    for (const it of items) {
      it.cursor.style.left = `${(100 * t) / data.duration}%`;
      if (it.row.values) it.value.textContent = fmt(valueAt(data, it.row, t), 4);
    }
  });
}
