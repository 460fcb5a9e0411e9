// The ZMP in the support polygon, in the sole frame (x forward, y left): the support polygon of
// the contacts in place now (data.support: one hull per phase, the others dashed), the ZMP's path
// over [0, T] and where it is now. Hidden without a contact.
import { fmt, niceStep, sampleAt } from './util.js';

export function initZmp(data, state, canvas) {
  const contact = data.contacts[0];
  if (!contact) {
    document.getElementById('zmp-card').style.display = 'none';
    return;
  }
  const [x0, x1, y0, y1] = contact.polygon;
  const phases = data.support && data.support.length
    ? data.support
    : [{ t: [0, data.duration], contacts: [contact.frame], hull: [[x0, y0], [x1, y0], [x1, y1], [x0, y1]] }];
  const hullX = phases.flatMap((p) => p.hull.map((v) => v[0]));
  const hullY = phases.flatMap((p) => p.hull.map((v) => v[1]));
  // The phase in place at t (the later one at a boundary, where the next contact touches down).
  const phaseAt = (t) => {
    let k = 0;
    phases.forEach((p, i) => { if (t >= p.t[0]) k = i; });
    return k;
  };
  const outline = (g, X, Y, hull) => {
    g.beginPath();
    hull.forEach(([x, y], i) => (i ? g.lineTo(X(x), Y(y)) : g.moveTo(X(x), Y(y))));
    g.closePath();
  };
  const draw = (t) => {
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== w * dpr) {
      canvas.width = w * dpr;
      canvas.height = h * dpr;
    }
    const g = canvas.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    // Extent: the polygon and the path, same scale on both axes; x to the right, y up.
    let ax = Math.min(...hullX, ...contact.zmp_x), bx = Math.max(...hullX, ...contact.zmp_x);
    let ay = Math.min(...hullY, ...contact.zmp_y), by = Math.max(...hullY, ...contact.zmp_y);
    const m = 0.15 * Math.max(bx - ax, by - ay);
    ax -= m;
    bx += m;
    ay -= m;
    by += m;
    const left = 46, bottom = 26, top = 8, right = 10;
    const s = Math.min((w - left - right) / (bx - ax), (h - top - bottom) / (by - ay));
    const ox = left + ((w - left - right) - s * (bx - ax)) / 2, oy = top + ((h - top - bottom) - s * (by - ay)) / 2;
    const X = (x) => ox + (x - ax) * s;
    const Y = (y) => oy + (by - y) * s;
    g.font = '11px system-ui, sans-serif';
    g.fillStyle = '#5b6776';
    g.strokeStyle = '#e3e7ec';
    const step = niceStep(Math.max(bx - ax, by - ay), 5);
    for (let x = Math.ceil(ax / step) * step; x <= bx; x += step) {
      g.beginPath();
      g.moveTo(X(x), Y(ay));
      g.lineTo(X(x), Y(by));
      g.stroke();
      g.fillText(fmt(x, 2), X(x) - 10, h - 10);
    }
    for (let y = Math.ceil(ay / step) * step; y <= by; y += step) {
      g.beginPath();
      g.moveTo(X(ax), Y(y));
      g.lineTo(X(bx), Y(y));
      g.stroke();
      g.fillText(fmt(y, 2), 4, Y(y) + 4);
    }
    g.fillText('x [m]', w - 40, h - 10);
    g.fillText('y [m]', 4, 12);
    const now = phaseAt(t);
    g.strokeStyle = '#1d7a4466';
    g.lineWidth = 1;
    g.setLineDash([4, 3]);
    phases.forEach((p, i) => {
      if (i === now) return;
      outline(g, X, Y, p.hull);
      g.stroke();
    });
    g.setLineDash([]);
    g.fillStyle = '#2e9e5b33';
    g.strokeStyle = '#1d7a44';
    g.lineWidth = 1.5;
    outline(g, X, Y, phases[now].hull);
    g.fill();
    g.stroke();
    canvas.dataset.contacts = phases[now].contacts.join(', ');
    g.strokeStyle = '#c2410c';
    g.lineWidth = 1.3;
    g.beginPath();
    contact.zmp_x.forEach((x, k) => (k ? g.lineTo(X(x), Y(contact.zmp_y[k])) : g.moveTo(X(x), Y(contact.zmp_y[k]))));
    g.stroke();
    const [k, a] = sampleAt(data, t);
    const zx = contact.zmp_x[k] * (1 - a) + contact.zmp_x[k + 1] * a;
    const zy = contact.zmp_y[k] * (1 - a) + contact.zmp_y[k + 1] * a;
    g.fillStyle = '#c2410c';
    g.beginPath();
    g.arc(X(zx), Y(zy), 5, 0, 2 * Math.PI);
    g.fill();
    g.fillStyle = '#1f2d3d';
    g.fillText(`ZMP (${fmt(zx, 3)}, ${fmt(zy, 3)}) m`, X(ax) + 4, Y(by) + 12);
    if (phases.length > 1) g.fillText(`support: ${phases[now].contacts.join(', ')}`, X(ax) + 4, Y(by) + 26);
  };
  state.onTime.push(draw);
  new ResizeObserver(() => draw(state.time)).observe(canvas);
}
