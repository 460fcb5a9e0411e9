// The viewer page in a real browser: Debian's headless Chromium driven by puppeteer-core.
//
//   node browser_test.mjs --node-modules DIR --page view.html --certificate certificate.json
//        --shots DIR [--expect-note TEXT] [--chromium /usr/bin/chromium]
//
// Checks, each printed as "ok" or "FAIL":
//   the page loads from file:// with no script error and no network request off file://;
//   the 3D canvas is drawn (not blank) and its pixels change when the time slider moves;
//   the rows shown are the certificate's constraints, one each, with the same verdicts (the worst
//   status of the constraint's entries), and their count;
//   the header's summary counts match the certificate's;
//   every sampled row value inside a proven interval entry's time box lies in its enclosure (the
//   samples and the certificate agree; the samples are the page's data, written by sipline);
//   clicking a row selects it and moves the time to its worst instant;
//   the ZMP panel draws each support phase's polygon (data.support) while the time is in it;
//   --expect-note: the page shows a note containing TEXT (e.g. missing meshes).
// Screenshots go to --shots. Exit 0 when every check passed, 1 otherwise; the last line is
// "N passed, M failed".
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
};
const nodeModules = opt('--node-modules');
const pagePath = opt('--page');
const certPath = opt('--certificate');
const shots = opt('--shots', '.');
const expectNote = opt('--expect-note', '');
const chromium = opt('--chromium', '/usr/bin/chromium');
if (!nodeModules || !pagePath || !certPath) {
  console.error('usage: browser_test.mjs --node-modules DIR --page view.html --certificate certificate.json --shots DIR');
  process.exit(2);
}
if (!fs.existsSync(chromium)) {
  console.error(`browser_test: ${chromium} not found (Debian: apt-get install chromium; scripts/install-deps.sh does)`);
  process.exit(1);
}
const puppeteer = createRequire(path.join(nodeModules, 'noop.js'))('puppeteer-core');

let passed = 0, failed = 0;
const check = (ok, what, detail = '') => {
  if (ok) {
    passed += 1;
    console.log(`ok    ${what}`);
  } else {
    failed += 1;
    console.log(`FAIL  ${what}${detail ? `: ${detail}` : ''}`);
  }
};

const cert = JSON.parse(fs.readFileSync(certPath, 'utf8'));
const rank = { violated: 0, undecided: 1, proven: 2 };
const expected = new Map();
for (const e of cert.entries) {
  const s = expected.get(e.constraint);
  if (s === undefined || rank[e.status] < rank[s]) expected.set(e.constraint, e.status);
}

fs.mkdirSync(shots, { recursive: true });
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sipline-chromium-'));
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  userDataDir: profile,
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-dev-shm-usage'],
});
const name = path.basename(path.dirname(path.resolve(pagePath)));
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1600, height: 1000, deviceScaleFactor: 1 });
  const errors = [];
  const offline = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const u = r.url();
    if (u.startsWith('file:') || u.startsWith('data:') || u.startsWith('blob:')) r.continue();
    else {
      offline.push(u);
      r.abort();
    }
  });
  await page.goto(pathToFileURL(path.resolve(pagePath)).href, { waitUntil: 'load', timeout: 60000 });
  await page.waitForFunction(() => window.siplineView !== undefined, { timeout: 30000 });
  await page.evaluate(() => window.siplineView.ready);
  check(errors.length === 0, 'the page runs without script errors', errors.join(' | '));
  check(offline.length === 0, 'the page requests nothing off file://', offline.join(' '));

  // The canvas: not blank, and it changes with the slider.
  const pixels = async () => page.evaluate(() => {
    window.siplineView.render();
    const c = document.getElementById('scene-canvas');
    const g = document.createElement('canvas');
    g.width = c.width;
    g.height = c.height;
    const x = g.getContext('2d');
    x.drawImage(c, 0, 0);
    const d = x.getImageData(0, 0, g.width, g.height).data;
    return { w: g.width, h: g.height, data: Array.from(d.filter((_, i) => i % 4 !== 3 && i % 16 < 4)) };
  });
  const setSlider = async (value) => {
    await page.$eval('#time', (s, v) => {
      s.value = String(v);
      s.dispatchEvent(new Event('input', { bubbles: true }));
    }, value);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  };
  await setSlider(0);
  const a = await pixels();
  await page.screenshot({ path: path.join(shots, `${name}_t0.png`) });
  const distinct = new Set();
  for (let i = 0; i + 2 < a.data.length; i += 3) distinct.add((a.data[i] << 16) | (a.data[i + 1] << 8) | a.data[i + 2]);
  check(a.w > 100 && a.h > 100 && distinct.size > 20, 'the 3D canvas is drawn (not blank)',
    `${a.w}x${a.h}, ${distinct.size} colours`);
  await setSlider(500);
  const b = await pixels();
  let changed = 0;
  for (let i = 0; i < Math.min(a.data.length, b.data.length); ++i) changed += a.data[i] !== b.data[i] ? 1 : 0;
  check(changed > 200, 'the canvas changes when the slider moves', `${changed} channel values changed`);
  const t = await page.evaluate(() => window.siplineView.state.time);
  const T = await page.evaluate(() => window.siplineView.data.duration);
  check(Math.abs(t - 0.5 * T) < 1e-9 * Math.max(1, T), 'the slider sets the time', `t = ${t}, T = ${T}`);
  await page.screenshot({ path: path.join(shots, `${name}_mid.png`) });

  // Rows: one per certificate constraint, same verdicts.
  const shown = await page.$$eval('#rows .row', (ns) => ns.map((n) => [n.dataset.name, n.dataset.status]));
  check(shown.length === expected.size, 'one row per certificate constraint',
    `${shown.length} shown, ${expected.size} in certificate.json`);
  const names = new Set(shown.map(([n]) => n));
  check(names.size === shown.length, 'no row is shown twice');
  const wrong = shown.filter(([n, s]) => expected.get(n) !== s);
  check(wrong.length === 0, "every row's verdict is the certificate's",
    wrong.slice(0, 5).map(([n, s]) => `${n}: ${s} vs ${expected.get(n)}`).join(', '));
  const ranks = shown.map(([, s]) => rank[s]);
  check(ranks.every((r, i) => i === 0 || ranks[i - 1] <= r), 'rows come worst verdict first');
  for (const k of ['violated', 'undecided', 'proven']) {
    const n = shown.filter(([, s]) => s === k).length;
    const count = await page.$eval(`.filter-${k}`, (e) => Number(e.textContent.split(' ')[1]));
    check(count === n, `the ${k} filter counts ${n} rows`, `shows ${count}`);
  }
  const summary = await page.$eval('#cert-summary', (e) => e.textContent);
  const s = cert.summary;
  check(summary.includes(`${s.proven} proven`) && summary.includes(`${s.violated} violated`) &&
    summary.includes(`${s.undecided} undecided`), "the header's certificate summary is the certificate's", summary);

  // The samples the page draws against the certificate: inside every proven enclosure.
  const outside = await page.evaluate(() => {
    const d = window.siplineView.data;
    const bad = [];
    let checked = 0;
    for (const r of d.rows) {
      if (!r.values) continue;
      for (const e of r.entries) {
        if (e.status !== 'proven' || e.interval < 0) continue;
        const [lo, hi] = e.enclosure;
        const tol = 1e-9 * Math.max(1, Math.abs(lo), Math.abs(hi));
        d.times.forEach((t, k) => {
          if (t < e.t[0] || t > e.t[1]) return;
          checked += 1;
          const v = r.values[k];
          if (!(v >= lo - tol && v <= hi + tol)) bad.push(`${r.name} at t = ${t}: ${v} not in [${lo}, ${hi}]`);
        });
      }
    }
    return { bad, checked };
  });
  check(outside.checked > 0 && outside.bad.length === 0,
    `every sampled value in a proven interval lies in its enclosure (${outside.checked} samples)`, outside.bad.slice(0, 3).join('; '));

  // The frames the page places against trajectory.csv (written by another writer of sipline's,
  // writeTrajectory) where the sample times coincide: every frame origin at every common time.
  const csvPath = path.join(path.dirname(certPath), 'trajectory.csv');
  if (fs.existsSync(csvPath)) {
    const lines = fs.readFileSync(csvPath, 'utf8').trim().split('\n');
    const head = lines[0].split(',');
    const csv = lines.slice(1).map((l) => l.split(',').map(Number));
    const view = await page.evaluate(() => {
      const d = window.siplineView.data;
      return { frames: d.frames, times: d.times, placements: d.placements };
    });
    let compared = 0, worst = 0, where = '';
    view.times.forEach((t, k) => {
      const j = (k * (csv.length - 1)) / (view.times.length - 1);  // common instants only
      if (Math.abs(j - Math.round(j)) > 1e-9) return;
      const row = csv[Math.round(j)];
      if (Math.abs(row[0] - t) > 1e-9 * Math.max(1, t)) {
        worst = Infinity;
        where = `time ${t} vs ${row[0]}`;
        return;
      }
      view.frames.forEach((f, i) => {
        ['x', 'y', 'z'].forEach((c, a) => {
          const col = head.indexOf(`${c}:${f}`);
          if (col < 0) return;
          const err = Math.abs(row[col] - view.placements[k][12 * i + a]) / Math.max(1, Math.abs(row[col]));
          compared += 1;
          if (err > worst) {
            worst = err;
            where = `${c}:${f} at t = ${t}`;
          }
        });
      });
    });
    // The page's placements carry 7 significant digits.
    check(compared > 0 && worst < 1e-6, `frame origins agree with trajectory.csv (${compared} values)`,
      `largest relative difference ${worst} (${where})`);
  }

  // A click on a row selects it and jumps to its worst instant.
  const target = await page.evaluate(() => {
    const rows = window.siplineView.data.rows;
    const r = rows[Math.min(2, rows.length - 1)];
    return { name: r.name, t: r.worst_t };
  });
  await page.evaluate(() => {
    const rows = document.querySelectorAll('#rows .row');
    rows[Math.min(2, rows.length - 1)].click();
  });
  const after = await page.evaluate(() => ({ t: window.siplineView.state.time, sel: window.siplineView.state.selected.name,
    title: document.getElementById('row-plot-title').textContent }));
  check(after.sel === target.name && Math.abs(after.t - target.t) < 1e-9 && after.title.includes(target.name),
    'clicking a row selects it and jumps to its worst instant', JSON.stringify(after));
  const plotPixels = await page.$eval('#row-plot canvas', (c) => c.width * c.height);
  check(plotPixels > 10000, "the selected row's plot is drawn", `${plotPixels} pixels`);
  await page.screenshot({ path: path.join(shots, `${name}_row.png`) });

  // The ZMP panel draws the support polygon of the contacts in place (data.support, one phase
  // after the other): at each phase's middle, the panel names that phase's contacts.
  const phases = await page.evaluate(() => (window.siplineView.data.support || []).map((p) => ({ t: p.t, contacts: p.contacts })));
  for (const p of phases) {
    const shown = await page.evaluate(async (t) => {
      window.siplineView.setTime(t);
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      return document.getElementById('zmp').dataset.contacts;
    }, 0.5 * (p.t[0] + p.t[1]));
    check(shown === p.contacts.join(', '), `the ZMP panel at t in [${p.t}] s draws the support of ${p.contacts.join(', ')}`,
      `it draws ${shown}`);
  }
  if (phases.length > 1) await page.screenshot({ path: path.join(shots, `${name}_support.png`) });

  // The pointer over the row plot reads out the value and the interval's certified enclosure.
  const over = await page.$('#row-plot .u-over');
  const box = await over.boundingBox();
  await page.mouse.move(box.x + box.width * 0.37, box.y + box.height / 2);
  const readout = await page.$eval('#row-plot-readout', (e) => e.textContent);
  const selected = await page.evaluate(() => window.siplineView.state.selected);
  check(readout.includes('t = ') && readout.includes('enclosure [') &&
    (selected.entries[0].interval < 0 || readout.includes('interval ')), 'the row plot reads out the enclosure under the pointer', readout);

  // The name filter shows the rows whose names contain the text, the verdict filter by verdict.
  const word = target.name.replace(/\[.*$/, '');
  await page.type('#rows-search', word);
  const visible = await page.$$eval('#rows .row', (ns) => ns.filter((n) => n.style.display !== 'none').map((n) => n.dataset.name));
  check(visible.length === shown.filter(([n]) => n.includes(word)).length && visible.every((n) => n.includes(word)),
    `the name filter '${word}' shows its ${visible.length} rows`);
  await page.$eval('#rows-search', (e) => {
    e.value = '';
    e.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.click('.filter-proven');
  const provenShown = await page.$$eval('#rows .row', (ns) => ns.filter((n) => n.style.display !== 'none').map((n) => n.dataset.status));
  check(provenShown.length === shown.filter(([, s]) => s === 'proven').length && provenShown.every((s) => s === 'proven'),
    'the proven filter shows the proven rows only');
  await page.click('.filter-all');

  // Arrow keys step one sample.
  await page.evaluate(() => window.siplineView.setTime(0));
  await page.focus('#play');
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => [window.siplineView.state.time, window.siplineView.data.times[1]]);
  check(Math.abs(stepped[0] - stepped[1]) < 1e-9, 'the right arrow steps one sample', JSON.stringify(stepped));

  if (expectNote) {
    const notes = await page.$$eval('#scene-notes .note', (ns) => ns.map((n) => n.textContent));
    check(notes.some((n) => n.includes(expectNote)), `the page notes "${expectNote}"`, notes.join(' | '));
  }
  console.log(`screenshots: ${shots}/${name}_{t0,mid,row}.png`);
} catch (e) {
  check(false, 'the page test ran to its end', e.stack || String(e));
} finally {
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
