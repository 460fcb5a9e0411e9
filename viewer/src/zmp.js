// The ZMP in the support polygon, in the sole frame (x forward, y left): the polygon, the ZMP's
// path over [0, T] and where it is now. Hidden without a contact.
import { fmt, niceStep, sampleAt } from './util.js';

export function initZmp(data, state, canvas) {
  const contact = data.contacts[0];
  if (!contact) {
    document.getElementById('zmp-card').style.display = 'none';
    return;
  }
  const [x0, x1, y0, y1] = contact.polygon;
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
    let ax = Math.min(x0, ...contact.zmp_x), bx = Math.max(x1, ...contact.zmp_x);
    let ay = Math.min(y0, ...contact.zmp_y), by = Math.max(y1, ...contact.zmp_y);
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
    g.fillStyle = '#2e9e5b33';
    g.strokeStyle = '#1d7a44';
    g.lineWidth = 1.5;
    g.fillRect(X(x0), Y(y1), (x1 - x0) * s, (y1 - y0) * s);
    g.strokeRect(X(x0), Y(y1), (x1 - x0) * s, (y1 - y0) * s);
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
  };
  state.onTime.push(draw);
  new ResizeObserver(() => draw(state.time)).observe(canvas);
}
