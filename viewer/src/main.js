// sipline view: the page of one plan. Reads the JSON that `sipline view` embedded (format
// sipline-view/1: dense samples of every frame's placement and every row's value, the
// certificate's entries) and draws it. Nothing is recomputed here beyond interpolation between
// samples for display: kinematics, row values and enclosures all come from sipline.
import { initScene } from './scene.js';
import { initRows } from './rows.js';
import { initRowPlot } from './rowplot.js';
import { initZmp } from './zmp.js';
import { initTorques } from './torques.js';
import { el, fmt, statusLabel } from './util.js';

function readData() {
  const node = document.getElementById('sipline-data');
  const data = JSON.parse(node.textContent);
  if (data.format !== 'sipline-view/1') throw new Error(`unknown data format ${data.format}`);
  // Non-finite numbers come as strings, as in sipline's other files.
  const number = (v) => (typeof v === 'number' ? v : v === 'inf' ? Infinity : v === '-inf' ? -Infinity : NaN);
  for (const r of data.rows) {
    r.bounds = r.bounds.map(number);
    r.margin = number(r.margin);
    for (const e of r.entries) e.enclosure = e.enclosure.map(number);
    // "nan" where the row is not evaluated (an extra contact's rows outside its phase).
    if (r.values) r.values = r.values.map(number);
  }
  for (const j of data.joints) {
    j.lower = number(j.lower);
    j.upper = number(j.upper);
    j.effort = number(j.effort);
  }
  return data;
}

function header(data) {
  const h = document.getElementById('header');
  const s = data.certificate.summary || {};
  const allProven = s.violated === 0 && s.undecided === 0;
  h.append(
    el('div', { class: 'brand' }, 'sipline'),
    el('div', { class: 'title' }, data.problem.name),
    el('span', { class: `chip status-${data.status}` }, data.status.replaceAll('_', ' ')),
    el('div', { class: 'facts' },
      el('span', {}, 'T = ', el('b', {}, `${fmt(data.duration, 4)} s`)),
      el('span', {}, 'objective ', el('b', {}, fmt(data.objective, 5))),
      el('span', {}, 'robot ', el('b', {}, data.robot.name || '?'), ` on ${data.robot.root}`)),
    el('div', { class: `cert ${allProven ? 'cert-ok' : s.violated ? 'cert-bad' : 'cert-undecided'}`, id: 'cert-summary' },
      el('span', { class: 'n proven' }, `${s.proven ?? 0} proven`),
      el('span', { class: 'n violated' }, `${s.violated ?? 0} violated`),
      el('span', { class: 'n undecided' }, `${s.undecided ?? 0} undecided`),
      el('span', { class: 'cert-note' }, `${data.certificate.entries} checks, order ${data.certificate.order}, ` +
        `bisection depth ≤ ${data.certificate.max_depth}`)),
  );
  document.title = `${data.problem.name} — sipline view (${allProven ? 'all proven' : statusLabel(s)})`;
}

function transport(data, state) {
  const T = data.duration;
  const play = el('button', { id: 'play', class: 'btn', title: 'play / pause (space); ← → step' }, '▶');
  const slider = el('input', { id: 'time', type: 'range', min: '0', max: '1000', step: '1', value: '0' });
  const readout = el('span', { id: 'time-readout', class: 'readout' });
  const speed = el('select', { id: 'speed', title: 'playback speed' },
    ...[0.1, 0.25, 0.5, 1, 2].map((s) => el('option', { value: String(s), ...(s === 0.5 ? { selected: '' } : {}) }, `${s}×`)));
  const loop = el('input', { id: 'loop', type: 'checkbox', checked: '' });
  document.getElementById('transport').append(play, slider, readout, el('label', {}, 'speed ', speed),
    el('label', {}, loop, ' loop'));
  state.onTime.push((t) => {
    slider.value = String(Math.round((t / T) * 1000));
    readout.textContent = `t = ${t.toFixed(3)} s  / ${T.toFixed(3)} s  (${((100 * t) / T).toFixed(1)} %)`;
  });
  slider.addEventListener('input', () => {
    state.pause();
    state.setTime((Number(slider.value) / 1000) * T);
  });
  play.addEventListener('click', () => (state.playing ? state.pause() : state.play()));
  // Keys: space plays or pauses, the arrows step one sample (with shift, ten).
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
    if (e.target.tagName === 'SELECT') return;
    if (e.code === 'Space') {
      e.preventDefault();
      state.playing ? state.pause() : state.play();
    } else if (e.code === 'ArrowLeft' || e.code === 'ArrowRight') {
      e.preventDefault();
      const dt = (T / (data.times.length - 1)) * (e.shiftKey ? 10 : 1);
      state.pause();
      state.setTime(state.time + (e.code === 'ArrowRight' ? dt : -dt));
    }
  });
  let last = null;
  const tick = (now) => {
    if (state.playing) {
      if (last !== null) {
        let t = state.time + ((now - last) / 1000) * Number(speed.value);
        if (t >= T) {
          if (loop.checked) t = t % T;
          else {
            t = T;
            state.pause();
          }
        }
        state.setTime(t);
      }
      last = now;
    } else {
      last = null;
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  state.onPlay.push((p) => (play.textContent = p ? '❚❚' : '▶'));
}

function main() {
  let data;
  try {
    data = readData();
  } catch (e) {
    document.body.prepend(el('div', { class: 'fatal' }, `sipline view: cannot read the plan's data: ${e.message}`));
    throw e;
  }
  const state = {
    time: 0,
    playing: false,
    onTime: [],
    onPlay: [],
    onSelect: [],
    selected: null,
    setTime(t) {
      this.time = Math.min(Math.max(t, 0), data.duration);
      for (const f of this.onTime) f(this.time);
    },
    play() {
      if (this.time >= data.duration) this.setTime(0);
      this.playing = true;
      for (const f of this.onPlay) f(true);
    },
    pause() {
      this.playing = false;
      for (const f of this.onPlay) f(false);
    },
    select(row, jump = true) {
      this.selected = row;
      for (const f of this.onSelect) f(row);
      if (jump) {
        this.pause();
        this.setTime(row.worst_t);
      }
    },
  };
  header(data);
  transport(data, state);
  const scene = initScene(data, state, document.getElementById('scene'));
  initRowPlot(data, state, document.getElementById('row-plot'));
  initRows(data, state, document.getElementById('rows'));
  initZmp(data, state, document.getElementById('zmp'));
  initTorques(data, state, document.getElementById('torques'));
  const notes = document.getElementById('scene-notes');
  const addNote = (text) => notes.append(el('div', { class: 'note' }, text));
  for (const n of data.notes) addNote(n);
  scene.onNote = addNote;
  if (data.rows.length) state.select(data.rows[0], false);
  state.setTime(data.rows.length && data.rows[0].status !== 'proven' ? data.rows[0].worst_t : 0);
  // For tests and the console: the data and the controls.
  window.siplineView = {
    data,
    state,
    setTime: (t) => state.setTime(t),
    render: () => scene.render(),
    ready: scene.ready,
  };
}

main();
