// Bundles the viewer page: src/main.js (three, urdf-loader, uPlot) and src/viewer.css with
// esbuild into one HTML template, sipline-view.html, that `sipline view` fills with a plan's data
// (it replaces the marker @SIPLINE_VIEW_DATA@ with JSON).
//
//   node viewer/build.mjs [--node-modules DIR] [--out FILE]
//
// --node-modules: where `npm ci` installed package-lock.json's packages (default viewer/node_modules;
// the CMake target sipline_viewer installs them into the build tree). Exit 1 on any build error.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  if (i + 1 >= args.length) {
    console.error(`build.mjs: ${name} needs a value`);
    process.exit(1);
  }
  return args[i + 1];
};
const nodeModules = path.resolve(option('--node-modules', path.join(here, 'node_modules')));
const out = path.resolve(option('--out', path.join(here, 'dist', 'sipline-view.html')));
if (!fs.existsSync(path.join(nodeModules, 'esbuild'))) {
  console.error(`build.mjs: ${nodeModules}/esbuild not found: run 'npm ci' (viewer/package-lock.json) first`);
  process.exit(1);
}
const esbuild = createRequire(path.join(nodeModules, 'noop.js'))('esbuild');

const common = {
  bundle: true,
  minify: true,
  write: false,
  logLevel: 'warning',
  nodePaths: [nodeModules],
  legalComments: 'none',
};
let js, css;
try {
  const r = await esbuild.build({
    ...common,
    entryPoints: [path.join(here, 'src', 'main.js')],
    format: 'iife',
    target: ['es2020'],
    outfile: 'viewer.js',
  });
  js = r.outputFiles[0].text;
  const c = await esbuild.build({
    ...common,
    entryPoints: [path.join(here, 'src', 'viewer.css')],
    outfile: 'viewer.css',
  });
  css = c.outputFiles[0].text;
} catch (e) {
  console.error(`build.mjs: esbuild failed: ${e.message}`);
  process.exit(1);
}
// The bundle goes inline in a <script>: esbuild escapes "</script" in strings; check anyway.
if (/<\/script/i.test(js) || /<\/style/i.test(css)) {
  console.error('build.mjs: the bundle contains a closing </script> or </style> tag');
  process.exit(1);
}
const template = fs.readFileSync(path.join(here, 'src', 'page.html'), 'utf8');
const page = template.replace('/*@CSS@*/', () => css).replace('/*@JS@*/', () => js);
if (!page.includes('@SIPLINE_VIEW_DATA@')) {
  console.error('build.mjs: src/page.html lacks the data marker @SIPLINE_VIEW_DATA@');
  process.exit(1);
}
fs.mkdirSync(path.dirname(out), { recursive: true });
fs.writeFileSync(out, page);
console.log(`build.mjs: wrote ${out} (${(page.length / 1024).toFixed(0)} KiB)`);
