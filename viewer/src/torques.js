// Joint torques as a fraction of their effort limits at the current time: a bar from the centre
// (−limit on the left, +limit on the right), with the largest fraction over the motion marked.
// The joints closest to their limits first; a click on a bar selects the torque's row.
import { el, fmt, valueAt } from './util.js';

export function initTorques(data, state, container) {
  const rows = data.rows.filter((r) => r.kind === 'torque' && r.values && Number.isFinite(r.bounds[1]) && r.bounds[1] > 0);
  if (!rows.length) {
    document.getElementById('torque-card').style.display = 'none';
    return;
  }
  const fraction = (r, v) => (v >= 0 ? v / r.bounds[1] : -v / r.bounds[0]);
  const peak = (r) => Math.max(...r.values.map((v) => Math.abs(fraction(r, v))));
  const sorted = rows.map((r) => ({ r, p: peak(r) })).sort((a, b) => b.p - a.p);
  const items = sorted.map(({ r, p }) => {
    const bar = el('div', { class: 'tbar' });
    const peakL = el('div', { class: 'tpeak', style: `left:${50 - 50 * Math.min(p, 1)}%` });
    const peakR = el('div', { class: 'tpeak', style: `left:${50 + 50 * Math.min(p, 1)}%` });
    const label = el('span', { class: 'tval' });
    const node = el('div', { class: 'trow', title: `${r.name}: limits [${fmt(r.bounds[0])}, ${fmt(r.bounds[1])}] N m; peak ${(100 * p).toFixed(0)} %` },
      el('span', { class: 'tname' }, r.name.replace(/^torque\[(.*)\]$/, '$1')),
      el('div', { class: 'ttrack' }, el('div', { class: 'tmid' }), peakL, peakR, bar),
      label);
    node.addEventListener('click', () => state.select(r));
    container.append(node);
    return { r, bar, label };
  });
  state.onTime.push((t) => {
    for (const { r, bar, label } of items) {
      const v = valueAt(data, r, t);
      const f = Math.max(-1.05, Math.min(1.05, v >= 0 ? v / r.bounds[1] : v / -r.bounds[0]));
      bar.style.left = `${f >= 0 ? 50 : 50 + 50 * f}%`;
      bar.style.width = `${50 * Math.abs(f)}%`;
      bar.style.background = Math.abs(f) > 0.9 ? '#d6373c' : Math.abs(f) > 0.7 ? '#e39b16' : '#4a6d8c';
      label.textContent = `${(100 * Math.abs(v >= 0 ? v / r.bounds[1] : v / r.bounds[0])).toFixed(0)} %`;
    }
  });
}
