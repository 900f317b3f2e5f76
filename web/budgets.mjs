// The web budgets, printed: the wasm's size raw and gzip -9 (after wasm-opt, as built), the
// whole bundle's gzip size, and the time from navigation to the app's first frame in headless
// Chromium (the median of five loads, each in a fresh browser context so nothing is cached).
//
//   node web/budgets.mjs          (after web/build.sh; web/budgets.sh does both)
//
// A figure, never a pass/fail on time: the machines are shared. The size aim of issue 7 is
// 1.5 MB gzip for the whole app; the script says whether the bundle is within it.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { chromium } from './e2e/node_modules/playwright-core/index.mjs';
import { firstFrame } from './e2e/harness.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(process.env.PIXELSTEP_ROOT || path.join(HERE, '..'));
const DIST = path.resolve(process.env.PIXELSTEP_DIST || path.join(ROOT, 'dist'));
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const AIM_GZIP = 1_500_000;
const LOADS = 5;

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
  const first = files.reduce((sum, f) => sum + gzipSize(path.join(DIST, f)), 0);
  console.log(`budgets: wasm ${raw.toLocaleString('en')} bytes raw, ${gz.toLocaleString('en')} bytes gzip -9`);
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

  const server = http.createServer((req, res) => {
    let p = path.join(DIST, decodeURIComponent(new URL(req.url, 'http://x').pathname));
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
  const times = [];
  try {
    for (let k = 0; k < LOADS; k++) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
      const page = await context.newPage();
      await page.goto(`${base}/#lesson=dda-line`, { waitUntil: 'commit' });
      const ms = await firstFrame(page);
      if (ms === null) throw new Error('the app drew no first frame within a minute');
      times.push(ms);
      await context.close();
    }
  } finally {
    await browser.close();
    server.close();
  }
  times.sort((a, b) => a - b);
  const median = times[Math.floor(times.length / 2)];
  console.log(
    `budgets: page load to first frame in headless Chromium (SwiftShader), median of ${LOADS}: ` +
      `${(median / 1000).toFixed(2)} s (all: ${times.map((t) => (t / 1000).toFixed(2)).join(', ')} s)`,
  );
}

main().catch((e) => {
  console.error(`budgets: ${e.message}`);
  process.exit(1);
});
