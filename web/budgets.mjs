// The web budgets: the main wasm's size raw, gzip -9 and brotli (after wasm-opt, as built),
// which fails above its ceiling; the whole first load's gzip size; and the time from navigation
// to the app's first frame in headless Chromium with its phases (the median of nine loads, each
// in a fresh browser context so nothing is cached), a figure that never fails: the machines are
// shared.
//
//   node web/budgets.mjs          (after web/build.sh; web/budgets.sh does both)
//   BEFORE=old/dist node web/budgets.mjs
//                                 also loads the bundle in old/dist, in turn with this one, and
//                                 prints both medians and their ratio (an old bundle without
//                                 phase marks shows only its total)
//
// The phases are performance marks: boot.js marks 'pixelstep:boot' (its module running),
// 'glue' (wasm-bindgen's JavaScript loaded), 'compiled' (the wasm compiled as it streamed in),
// 'instantiated' (and started), 'first-frame' (eframe has sized the canvas); the app marks
// 'app' (created), 'first-pass' (egui's first pass, which installs the fonts), 'fonts' (the
// first pass with them, egui's fonts built) and 'laid-out' (that pass's layout done).
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { chromium } from './e2e/node_modules/playwright-core/index.mjs';
import { firstFrame } from './e2e/harness.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(process.env.PIXELSTEP_ROOT || path.join(HERE, '..'));
const DIST = path.resolve(process.env.PIXELSTEP_DIST || path.join(ROOT, 'dist'));
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
// The main wasm's ceiling, gzip -9: the check fails above it. Issue 33's aim is 1,200,000;
// the ceiling comes down to it as the module does, and never goes up.
const WASM_CEILING_GZIP = 1_420_000;
const WASM_AIM_GZIP = 1_200_000;
const AIM_GZIP = 1_500_000;
const LOADS = 9;

const MIME = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.wasm': 'application/wasm',
  '.css': 'text/css',
};

// GNU gzip -9, as web/build.sh and the README measure (node's zlib packs a little worse).
function gzipSize(file) {
  return execFileSync('gzip', ['-9', '-c', file], { maxBuffer: 1 << 30 }).length;
}

async function main() {
  // The script module (students' code) loads only when Your code is opened: it is reported on
  // its own, and the first load's aim is the rest.
  const later = (f) => /^pixelstep-script|^script-worker/.test(f);
  const all = fs.readdirSync(DIST).filter((f) => fs.statSync(path.join(DIST, f)).isFile());
  const files = all.filter((f) => !later(f));
  const wasm = path.join(DIST, 'pixelstep_bg.wasm');
  if (!fs.existsSync(wasm)) throw new Error(`${wasm} is missing: run web/build.sh first`);
  const raw = fs.statSync(wasm).size;
  const gz = gzipSize(wasm);
  const br = zlib.brotliCompressSync(fs.readFileSync(wasm), {
    params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 11, [zlib.constants.BROTLI_PARAM_SIZE_HINT]: raw },
  }).length;
  const first = files.reduce((sum, f) => sum + gzipSize(path.join(DIST, f)), 0);
  const over = gz > WASM_CEILING_GZIP;
  if (over) process.exitCode = 1;
  console.log(
    `budgets: wasm ${raw.toLocaleString('en')} bytes raw, ${gz.toLocaleString('en')} bytes gzip -9, ` +
      `${br.toLocaleString('en')} bytes brotli: ${over ? 'OVER' : 'within'} its ` +
      `${WASM_CEILING_GZIP.toLocaleString('en')}-byte ceiling (the aim: ${WASM_AIM_GZIP.toLocaleString('en')})`,
  );
  console.log(
    `budgets: the first load (${files.length} files) ${first.toLocaleString('en')} bytes gzip -9: ` +
      (first <= AIM_GZIP ? 'within' : 'OVER') + ` the ${AIM_GZIP.toLocaleString('en')}-byte aim`,
  );
  const script = path.join(DIST, 'pixelstep-script_bg.wasm');
  if (fs.existsSync(script)) {
    const module = all.filter(later).reduce((sum, f) => sum + gzipSize(path.join(DIST, f)), 0);
    console.log(
      `budgets: the script module (Your code, loaded when opened): wasm ` +
        `${fs.statSync(script).size.toLocaleString('en')} bytes raw, ` +
        `${gzipSize(script).toLocaleString('en')} bytes gzip -9; ` +
        `with its JavaScript ${module.toLocaleString('en')} bytes gzip -9`,
    );
  }

  // This bundle at /, the one to compare with (BEFORE) at /before/.
  const BEFORE = process.env.BEFORE ? path.resolve(process.env.BEFORE) : null;
  const server = http.createServer((req, res) => {
    let rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let root = DIST;
    if (BEFORE && rel.startsWith('/before/')) {
      root = BEFORE;
      rel = rel.slice('/before'.length);
    }
    let p = path.join(root, rel);
    if (p.endsWith(path.sep)) p = path.join(p, 'index.html');
    fs.readFile(p, (err, data) => {
      if (err) {
        res.writeHead(404);
        res.end();
        return;
      }
      res.writeHead(200, { 'content-type': MIME[path.extname(p)] || 'application/octet-stream' });
      res.end(data);
    });
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const base = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-dev-shm-usage',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
    ],
  });
  const bundles = [{ name: 'this bundle', url: `${base}/`, times: [], phases: [] }];
  if (BEFORE) bundles.push({ name: `before (${process.env.BEFORE})`, url: `${base}/before/`, times: [], phases: [] });
  try {
    // In turn, so that both see the same machine at the same moments.
    for (let k = 0; k < LOADS; k++) {
      for (const bundle of bundles) {
        const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
        const page = await context.newPage();
        await page.goto(`${bundle.url}#lesson=dda-line`, { waitUntil: 'commit' });
        const ms = await firstFrame(page);
        if (ms === null) throw new Error(`${bundle.name}: the app drew no first frame within a minute`);
        bundle.times.push(ms);
        bundle.phases.push(await phases(page));
        await context.close();
      }
    }
  } finally {
    await browser.close();
    server.close();
  }
  const median = (xs) => {
    const s = [...xs].sort((a, b) => a - b);
    return s[Math.floor(s.length / 2)];
  };
  for (const bundle of bundles) {
    console.log(
      `budgets: ${bundle.name}: page load to first frame in headless Chromium (SwiftShader), median of ${LOADS}: ` +
        `${(median(bundle.times) / 1000).toFixed(3)} s (all: ${bundle.times.map((t) => (t / 1000).toFixed(2)).join(', ')} s)`,
    );
    const names = Object.keys(bundle.phases[0] || {});
    if (names.length) {
      const row = names.map((n) => `${n} ${median(bundle.phases.map((p) => p[n] ?? NaN)).toFixed(0)}`);
      console.log(`budgets: ${bundle.name}: its phases, each the median ms from the one before: ${row.join(', ')}`);
    }
  }
  if (process.exitCode) {
    console.error(
      `budgets: FAILED: the main wasm is ${gz.toLocaleString('en')} bytes gzip -9, over its ` +
        `${WASM_CEILING_GZIP.toLocaleString('en')}-byte ceiling (web/weigh.py's table above says where it goes)`,
    );
  }
  if (bundles.length === 2) {
    console.log(
      `budgets: first frame, this bundle ÷ before: ${(median(bundles[0].times) / median(bundles[1].times)).toFixed(2)}`,
    );
  }
}

// The start's phases in one load: each mark's milliseconds after the one before it (the
// navigation's start first, then the wasm's download from the resource timing), in the order
// they came.
function phases(page) {
  return page.evaluate(() => {
    const marks = performance.getEntriesByType('mark').filter((m) => m.name.startsWith('pixelstep:'));
    const wasm = performance.getEntriesByType('resource').find((r) => /pixelstep_bg\.wasm/.test(r.name));
    const points = marks.map((m) => [m.name.slice('pixelstep:'.length), m.startTime]);
    if (wasm) points.push(['wasm downloaded', wasm.responseEnd]);
    points.sort((a, b) => a[1] - b[1]);
    const out = {};
    let before = 0;
    for (const [name, t] of points) {
      out[name] = t - before;
      before = t;
    }
    return out;
  });
}

main().then(() => process.exit(process.exitCode ?? 0)).catch((e) => {
  console.error(`budgets: ${e.message}`);
  process.exit(1);
});
