// The selected row over [0, T] (uPlot): the sampled value, its bounds, the certificate's
// enclosure on every interval as a box coloured by verdict, witnesses of violations (×), the
// instant of an instant row, and the current time. A click on the plot moves the time there.
import uPlot from 'uplot';
import { el, fmt, STATUS_COLOR } from './util.js';

function yRange(row) {
  let lo = Infinity, hi = -Infinity;
  const grow = (v) => {
    if (Number.isFinite(v)) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
  };
  (row.values || []).forEach(grow);
  for (const e of row.entries) {
    if (e.interval >= 0 || row.at >= 0) e.enclosure.forEach(grow);
  }
  const span = Math.max(hi - lo, 1e-9 * Math.max(1, Math.abs(hi)));
  // A bound far from the curve would flatten it: it is named in the legend instead.
  const shown = [];
  const off = [];
  for (const b of row.bounds) {
    if (!Number.isFinite(b)) continue;
    if (b > lo - 1.5 * span && b < hi + 1.5 * span) {
      shown.push(b);
      grow(b);
    } else off.push(b);
  }
  if (!(hi > lo)) {
    hi = lo + 1;
    lo -= 1;
  }
  const pad = 0.08 * (hi - lo);
  return { min: lo - pad, max: hi + pad, shown, off };
}

export function initRowPlot(data, state, container) {
  const title = document.getElementById('row-plot-title');
  const legend = document.getElementById('row-plot-legend');
  const readout = el('div', { id: 'row-plot-readout' });
  container.parentNode.insertBefore(readout, container);
  let plot = null;
  let row = null;
  let range = null;

  const drawOverlay = (u) => {
    if (!row) return;
    const g = u.ctx;
    const X = (t) => u.valToPos(t, 'x', true);
    const Y = (v) => u.valToPos(Math.min(Math.max(v, range.min), range.max), 'y', true);
    g.save();
    g.beginPath();
    g.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height);
    g.clip();
    for (const e of row.entries) {
      const c = STATUS_COLOR[e.status];
      if (row.at >= 0) {
        const x = X(e.t[0]);
        g.strokeStyle = c;
        g.lineWidth = 3 * devicePixelRatio;
        g.beginPath();
        g.moveTo(x, Y(e.enclosure[0]) + 3);
        g.lineTo(x, Y(e.enclosure[1]) - 3);
        g.stroke();
        g.fillStyle = `${c}22`;
        g.fillRect(x - 6 * devicePixelRatio, Y(row.bounds[1]), 12 * devicePixelRatio, Y(row.bounds[0]) - Y(row.bounds[1]));
        continue;
      }
      const x0 = e.interval >= 0 ? X(e.t[0]) : u.bbox.left;
      const x1 = e.interval >= 0 ? X(e.t[1]) : u.bbox.left + u.bbox.width;
      const y0 = Y(e.enclosure[1]), y1 = Y(e.enclosure[0]);
      g.fillStyle = `${c}${e.interval >= 0 ? '40' : '1c'}`;
      g.fillRect(x0, y0, x1 - x0, Math.max(1, y1 - y0));
      g.strokeStyle = `${c}cc`;
      g.lineWidth = devicePixelRatio;
      g.strokeRect(x0, y0, x1 - x0, Math.max(1, y1 - y0));
      if (e.witness) {
        const wx = X(e.witness.t), wy = Y(e.witness.value), s = 6 * devicePixelRatio;
        g.strokeStyle = STATUS_COLOR.violated;
        g.lineWidth = 2.5 * devicePixelRatio;
        g.beginPath();
        g.moveTo(wx - s, wy - s);
        g.lineTo(wx + s, wy + s);
        g.moveTo(wx + s, wy - s);
        g.lineTo(wx - s, wy + s);
        g.stroke();
      }
    }
    // Current time.
    const xt = X(state.time);
    g.strokeStyle = '#1f2d3d';
    g.lineWidth = devicePixelRatio;
    g.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
    g.beginPath();
    g.moveTo(xt, u.bbox.top);
    g.lineTo(xt, u.bbox.top + u.bbox.height);
    g.stroke();
    g.restore();
  };

  const build = (r) => {
    row = r;
    range = yRange(r);
    if (plot) plot.destroy();
    const xs = data.times;
    const series = [{}];
    const cols = [xs];
    if (r.values) {
      series.push({ label: `${r.name} (sampled)`, stroke: '#1f2d3d', width: 1.6, points: { show: false } });
      cols.push(r.values.map((v) => (Number.isFinite(v) ? v : null)));  // a gap outside the row's phase
    }
    for (const [i, b] of range.shown.entries()) {
      series.push({ label: i === 0 && range.shown.length > 1 ? 'lower bound' : range.shown.length > 1 ? 'upper bound' : b === r.bounds[0] ? 'lower bound' : 'upper bound',
        stroke: '#8a94a3', dash: [6, 4], width: 1.2, points: { show: false } });
      cols.push(xs.map(() => b));
    }
    const w = container.clientWidth || 800, h = container.clientHeight || 260;
    plot = new uPlot({
      width: w,
      height: h,
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false }, points: { show: false } },
      scales: { x: { time: false, range: [0, data.duration] }, y: { range: () => [range.min, range.max] } },
      axes: [
        { label: 't [s]', stroke: '#3b4a5a', grid: { stroke: '#e3e7ec' }, size: 44 },
        { label: r.unit ? `value [${r.unit}]` : 'value', stroke: '#3b4a5a', grid: { stroke: '#e3e7ec' }, size: 78,
          values: (u, ticks) => ticks.map((v) => fmt(v, 4)) },
      ],
      series,
      hooks: {
        draw: [drawOverlay],
        setCursor: [
          (u) => {
            const i = u.cursor.idx;
            if (i === null || i === undefined || u.cursor.left < 0) {
              readout.textContent = '';
              return;
            }
            const t = u.posToVal(u.cursor.left, 'x');
            const e = r.entries.find((x) => x.interval >= 0 && t >= x.t[0] && t <= x.t[1]) ||
              r.entries.find((x) => x.interval < 0);
            const parts = [`t = ${fmt(t, 4)} s`];
            if (r.values) parts.push(`value ${fmt(r.values[i], 5)} ${r.unit}`);
            if (e) {
              parts.push(`${e.interval >= 0 ? `interval ${e.interval} [${fmt(e.t[0], 4)}, ${fmt(e.t[1], 4)}] s` : 'over [0, T]'}: ` +
                `enclosure [${fmt(e.enclosure[0], 5)}, ${fmt(e.enclosure[1], 5)}]${e.one_sided === 'lower' ? ' (lower end only)' : ''}, margin ${fmt(e.margin, 3)}, ${e.status}` +
                `${e.depth ? `, depth ${e.depth}` : ''}${e.witness ? `, witness ${fmt(e.witness.value, 5)} at ${fmt(e.witness.t, 4)} s` : ''}`);
            }
            readout.textContent = parts.join(' · ');
          },
        ],
      },
    }, cols, container);
    plot.over.addEventListener('click', (ev) => {
      const t = plot.posToVal(ev.offsetX, 'x');
      state.pause();
      state.setTime(t);
    });
    const worst = r.entries.reduce((a, e) => (a === null || e.margin < a.margin ? e : a), null);
    title.replaceChildren(
      el('span', { class: `chip status-${r.status === 'proven' ? 'converged_certified' : r.status}` }, r.status),
      el('b', {}, ` ${r.name}`),
      `  bounds [${fmt(r.bounds[0])}, ${fmt(r.bounds[1])}] ${r.unit}`,
      `  · worst margin ${fmt(r.margin, 4)} ${r.unit} at t = ${fmt(r.worst_t, 4)} s`,
      worst && worst.depth ? `  · bisection depth ${worst.depth}` : '');
    const parts = [
      el('span', { class: 'key' }, el('i', { class: 'sw', style: `background:${STATUS_COLOR.proven}66` }), 'certified enclosure, proven'),
      el('span', { class: 'key' }, el('i', { class: 'sw', style: `background:${STATUS_COLOR.undecided}66` }), 'undecided'),
      el('span', { class: 'key' }, el('i', { class: 'sw', style: `background:${STATUS_COLOR.violated}66` }), 'violated (× witness)'),
    ];
    if (r.entries.length && r.entries[0].interval < 0 && !(r.at >= 0)) {
      parts.push(el('span', { class: 'key' }, 'band: the enclosure over [0, T] (control points, convex hull)'));
    }
    if (r.at >= 0) parts.push(el('span', { class: 'key' }, `instant t = ${fmt(r.at, 4)} s: enclosure (bar) against target ± tolerance`));
    if (r.entries.some((e) => e.one_sided === 'lower')) {
      parts.push(el('span', { class: 'key' }, 'one-sided: only the enclosures\' lower ends bound the row over the uncertain box (their upper ends are the corners\' hull)'));
    }
    for (const b of range.off) {
      const peak = Math.max(...(r.values || []).filter(Number.isFinite).map(Math.abs), ...r.entries.flatMap((e) => e.enclosure.map(Math.abs)));
      parts.push(el('span', { class: 'key off' }, `bound ${fmt(b)} ${r.unit} off the plot (${((100 * peak) / Math.abs(b)).toFixed(0)} % used)`));
    }
    legend.replaceChildren(...parts);
  };

  state.onSelect.push(build);
  state.onTime.push(() => plot && plot.redraw(false, false));
  new ResizeObserver(() => {
    if (plot) plot.setSize({ width: container.clientWidth, height: container.clientHeight });
  }).observe(container);
}
