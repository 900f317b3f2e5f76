// What the browser tests share (e2e.mjs, nowebgl.mjs, screens.mjs): where the bundle is, how
// Chromium is started, a static server for dist/, waiting for the app to start, and the `ok` /
// `check` lines with their tally.
// Env: PIXELSTEP_ROOT (project dir; default two levels up), PIXELSTEP_DIST (default $ROOT/dist),
// CHROMIUM (default /usr/bin/chromium).

import { execFileSync } from 'node:child_process';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const ROOT = path.resolve(process.env.PIXELSTEP_ROOT || path.join(HERE, '..', '..'));
export const DIST = path.resolve(process.env.PIXELSTEP_DIST || path.join(ROOT, 'dist'));
export const SHOTS = path.join(ROOT, 'target', 'e2e');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

// Headless Chromium as it runs on these machines (see BUILD-NOTES): SwiftShader for WebGL.
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-dev-shm-usage',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  // Playwright itself passes a fresh temporary --user-data-dir (it refuses one in args).
];

// Every lesson id, in the registry's order, from the one list (`src/lessons/mod.rs`, `all()`),
// as `pixelstep list` prints it (the native binary; cargo builds it first if it is not built,
// and the test command has built it for `cargo test`). firefox.py asks the same way.
export const LESSONS = execFileSync('cargo', ['run', '--quiet', '--locked', '--bin', 'pixelstep', '--', 'list'], {
  cwd: ROOT,
  encoding: 'utf8',
  stdio: ['ignore', 'pipe', 'inherit'],
})
  .split('\n')
  .map((line) => line.trim().split(/\s+/)[0])
  .filter(Boolean);
if (LESSONS.length < 2) throw new Error(`pixelstep list gave no lessons: ${JSON.stringify(LESSONS)}`);

export const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.css': 'text/css; charset=utf-8',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
};

// ---- the app ---------------------------------------------------------------------------------
/**
 * True in the page once the app has started: its link written (with `at=`, the step), the loading text
 * gone and the canvas sized for a first frame. For `page.waitForFunction` (it runs in the page,
 * so it uses nothing from here).
 */
export const appStarted = () => {
  const c = document.getElementById('pixelstep_canvas');
  return (
    /[#&]at=/.test(location.hash) &&
    !document.getElementById('pixelstep_status') &&
    c !== null &&
    !(c.width === 300 && c.height === 150)
  );
};

// Milliseconds from navigation to the app's first full frame (the one that writes the view's
// hash with its step), in headless Chromium (web/budgets.mjs, web/e2e/speed.mjs); null when no
// such frame comes within READY_TIMEOUT_MS (the check that the app starts then says why).
export const firstFrame = (page) =>
  page.evaluate(
    (timeout) =>
      new Promise((resolve) => {
        const done = () => /[#&]at=/.test(location.hash) && !document.getElementById('pixelstep_status');
        const poll = () =>
          done() ? resolve(performance.now()) : performance.now() > timeout ? resolve(null) : requestAnimationFrame(poll);
        poll();
      }),
    READY_TIMEOUT_MS,
  );

/** How long the app may take to start (the wasm compiled, the first frame drawn). */
export const READY_TIMEOUT_MS = 60_000;

/**
 * Waits until the app has started in `target` (a Page, or an iframe's Frame), see `appStarted`;
 * with `problems` (from a test's `watch`), it stops early at the first problem the page shows.
 * Resolves to nothing (so that `check` counts it as passed), throws on a timeout or a problem.
 */
export async function waitReady(target, problems = null) {
  const started = target.waitForFunction(appStarted, null, { timeout: READY_TIMEOUT_MS, polling: 100 });
  await (problems ? Promise.race([started, problems.fatal]) : started);
}

/** The link in `target`'s address without its step: the inputs and the view. */
export const inputsOf = (target) =>
  target.evaluate(() => {
    const q = new URLSearchParams(location.hash.slice(1));
    q.delete('at');
    return q.toString();
  });

/** Waits, up to `timeout` ms, until `target`'s inputs (see `inputsOf`) are other than `before`. */
export const inputsChange = (target, before, timeout) =>
  target.waitForFunction(
    (b) => {
      const q = new URLSearchParams(location.hash.slice(1));
      q.delete('at');
      return q.toString() !== b;
    },
    before,
    { timeout },
  );

/**
 * Reads `read()` (an async function) until `test` passes on what it gives, every `every` ms for
 * up to `timeout` ms, and resolves to that; throws, naming `what` and the last value read, on
 * a timeout.
 */
export async function readUntil(read, test, what, timeout, every = 100) {
  const t0 = Date.now();
  let value = await read();
  while (!test(value)) {
    if (Date.now() - t0 > timeout) throw new Error(`timed out waiting for ${what}: ${JSON.stringify(value).slice(0, 400)}`);
    await new Promise((resolve) => setTimeout(resolve, every));
    value = await read();
  }
  return value;
}

/**
 * A test's alarm for a page's first problem: `fatal` rejects with the first `what` that `fail`
 * is called with (and is never an unhandled rejection), so that `waitReady` can stop early.
 */
export function alarm() {
  let fail;
  const fatal = new Promise((_, reject) => {
    fail = (what) => reject(new Error(what));
  });
  fatal.catch(() => {});
  return { fatal, fail };
}

// ---- assertions ---------------------------------------------------------------------------------
/** How many checks passed and failed so far. */
export const tally = { passed: 0, failed: 0 };

/** Prints `name` as passed or failed (with `detail`), counts it, and returns `cond`. */
export function ok(name, cond, detail = '') {
  if (cond) {
    tally.passed++;
    console.log(`  ok    ${name}`);
  } else {
    tally.failed++;
    console.log(`  FAIL  ${name}${detail ? `: ${detail}` : ''}`);
  }
  return cond;
}

/** Runs `fn`: passes when it returns true or nothing, fails on false, a text (the detail) or a throw. */
export async function check(name, fn) {
  try {
    const res = await fn();
    return ok(name, res === undefined || res === true, res === false ? 'condition false' : String(res ?? ''));
  } catch (e) {
    return ok(name, false, String(e?.message ?? e).split('\n')[0]);
  }
}

/** Runs the test `main` (a throw counts as one failed check), then finishes as `what`. */
export async function run(what, main) {
  try {
    await main();
  } catch (e) {
    ok(`${what} run`, false, String(e?.stack ?? e));
  }
  finish(what);
}

/** Prints the last line, `<what>: N passed, M failed`, and exits 1 when any failed. */
export function finish(what) {
  console.log(`${what}: ${tally.passed} passed, ${tally.failed} failed`);
  process.exit(tally.failed > 0 ? 1 : 0);
}

// Watch a page for console errors, uncaught exceptions and failed requests.
export function watch(page, label) {
  // `fatal` rejects at the first problem, so that waiting for the app to start can stop early.
  const { fatal, fail } = alarm();
  const problems = { console: [], page: [], requests: [], fatal };
  page.on('console', (msg) => {
    const t = msg.type();
    // Errors, and warnings from the app or the page (Chromium's own note that reading pixels
    // back stalls the GPU, which headless SwiftShader prints, is not the app's).
    const chromiums = t === 'warning' && /GPU stall due to ReadPixels/.test(msg.text());
    if (t === 'error' || (t === 'warning' && !chromiums)) {
      problems.console.push(`${t}: ${msg.text()}`);
      fail(`console ${t}: ${msg.text()}`);
    }
    if (t === 'error' || t === 'warning') console.log(`  [${label} console.${t}] ${msg.text()}`);
  });
  page.on('pageerror', (err) => {
    problems.page.push(String(err?.message ?? err));
    fail(`page error: ${err?.message ?? err}`);
    console.log(`  [${label} pageerror] ${err?.message ?? err}`);
  });
  page.on('requestfailed', (req) => {
    const why = `${req.url()} (${req.failure()?.errorText ?? 'failed'})`;
    problems.requests.push(why);
    fail(`request failed: ${why}`);
    console.log(`  [${label} requestfailed] ${why}`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400) {
      const why = `${res.url()} (HTTP ${res.status()})`;
      problems.requests.push(why);
      fail(`request failed: ${why}`);
      console.log(`  [${label} http error] ${why}`);
    }
  });
  return problems;
}

export function checkProblems(label, problems) {
  ok(`${label}: no console errors or warnings`, problems.console.length === 0, problems.console.join(' | '));
  ok(`${label}: no page errors`, problems.page.length === 0, problems.page.join(' | '));
  ok(`${label}: no failed requests`, problems.requests.length === 0, problems.requests.join(' | '));
}

// ---- static server ------------------------------------------------------------------------------
/**
 * How a test `what` starts: with the bundle built (else a failed check, and null), the
 * screenshot folder made, and dist/ served (with `extra`, as `startServer` takes it). The
 * server and its address, `http://127.0.0.1:<port>`.
 */
export async function serveDist(what, extra = {}) {
  if (!fs.existsSync(path.join(DIST, 'index.html'))) {
    ok('dist/index.html exists', false, `${DIST}/index.html missing: run web/build.sh first`);
    return null;
  }
  fs.mkdirSync(SHOTS, { recursive: true });
  const server = await startServer(extra);
  const base = `http://127.0.0.1:${server.address().port}`;
  console.log(`${what}: serving ${DIST} at ${base}`);
  return { server, base };
}

/**
 * Serves dist/ on 127.0.0.1 at a free port; `extra` maps a path to [content type, body] for
 * pages of the test's own (e.g. a page that embeds the app).
 */
export function startServer(extra = {}) {
  const server = http.createServer((req, res) => {
    let rel;
    try {
      rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    } catch {
      res.writeHead(400).end('bad request');
      return;
    }
    if (Object.hasOwn(extra, rel)) {
      const [type, body] = extra[rel];
      res.writeHead(200, { 'Content-Type': type, 'Cache-Control': 'no-store' });
      res.end(body);
      return;
    }
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.join(DIST, path.normalize(rel));
    if (!file.startsWith(DIST + path.sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    fs.readFile(file, (err, body) => {
      if (err) {
        res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
        return;
      }
      res.writeHead(200, {
        'Content-Type': MIME[path.extname(file).toLowerCase()] || 'application/octet-stream',
        'Cache-Control': 'no-store',
      });
      res.end(body);
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}
