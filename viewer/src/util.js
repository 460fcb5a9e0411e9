// Small DOM and number helpers of the viewer page.

// el('div', {class: 'x'}, child, 'text', ...): an element with attributes and children.
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return e;
}

// A number for people: `digits` significant digits, no exponent between 1e-3 and 1e6.
export function fmt(v, digits = 4) {
  if (v === Infinity) return '∞';
  if (v === -Infinity) return '−∞';
  if (typeof v !== 'number' || Number.isNaN(v)) return '–';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-3) return v.toExponential(Math.max(0, digits - 2)).replace('e+', 'e');
  return Number(v.toPrecision(digits)).toString();
}

export const STATUS_COLOR = {
  proven: '#2e9e5b',
  violated: '#d6373c',
  undecided: '#e39b16',
};

export function statusLabel(summary) {
  const parts = [];
  if (summary.violated) parts.push(`${summary.violated} violated`);
  if (summary.undecided) parts.push(`${summary.undecided} undecided`);
  return parts.join(', ') || 'all proven';
}

// Index and fraction of time t in the sample times (uniform: t_k = k T / (n - 1)).
export function sampleAt(data, t) {
  const n = data.times.length;
  const x = Math.min(Math.max(t / data.duration, 0), 1) * (n - 1);
  const k = Math.min(Math.floor(x), n - 2);
  return [k, x - k];
}

// A row's value at t, linear between samples (display only).
export function valueAt(data, row, t) {
  if (!row.values) return NaN;
  const [k, f] = sampleAt(data, t);
  return row.values[k] * (1 - f) + row.values[k + 1] * f;
}

// A tick step of 1, 2 or 5 times a power of ten giving about `n` ticks over `span`.
export function niceStep(span, n = 5) {
  const raw = span / Math.max(n, 1);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}
