// A browser without WebGL gets a clear message, not a blank page (web/boot.js), in headless
// Chromium driven by playwright-core.
//
//   web/build.sh && node web/e2e/nowebgl.mjs
//
// Serves dist/ itself on 127.0.0.1 (a free port). With WebGL turned off (--disable-webgl) the page
// must explain what is missing and how to turn it on, and not download the wasm; when WebGL is
// there for boot.js's test but not for the app's canvas, the app's own failure must stay on the
// page; with WebGL 1 only (eframe falls back to it) and with WebGL on, the app must start.
// Env: PIXELSTEP_ROOT (project dir; default two levels up), PIXELSTEP_DIST (default $ROOT/dist),
// CHROMIUM (default /usr/bin/chromium). Screenshots: target/e2e/nowebgl*.png.
// Last line: "nowebgl: N passed, M failed"; exit code 1 when M > 0.

import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, SHOTS, check, ok, run, serveDist, waitReady } from './harness.mjs';

const TIMEOUT_MS = 60_000;
const VIEWPORT = { width: 1280, height: 800 };

// The flags of e2e.mjs.
// Debian's chromium: --disable-webgl makes getContext('webgl2') and getContext('webgl') return
// null (so does --disable-3d-apis); --disable-webgl2 leaves WebGL 1.
const NO_WEBGL = ['--disable-webgl'];
const WEBGL1_ONLY = ['--disable-webgl2'];




// ---- page helpers -------------------------------------------------------------------------------
// Records what the page asked for, its uncaught errors and its console errors.
function watch(page, label) {
  const seen = { requests: [], pageErrors: [], consoleErrors: [] };
  page.on('request', (req) => seen.requests.push(new URL(req.url()).pathname));
  page.on('pageerror', (err) => {
    seen.pageErrors.push(String(err?.message ?? err));
    console.log(`  [${label} pageerror] ${err?.message ?? err}`);
  });
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') {
      if (msg.type() === 'error') seen.consoleErrors.push(msg.text());
      console.log(`  [${label} console.${msg.type()}] ${msg.text()}`);
    }
  });
  return seen;
}

const webglOf = (page) =>
  page.evaluate(() =>
    ['webgl2', 'webgl'].map((k) => {
      try {
        return document.createElement('canvas').getContext(k) !== null;
      } catch {
        return false;
      }
    }),
  );

// The status box's box, text and role, once boot.js has turned it into a message.
async function messageOf(page) {
  await page.waitForSelector('#pixelstep_status.message', { state: 'visible', timeout: TIMEOUT_MS });
  return page.evaluate(() => {
    const s = document.getElementById('pixelstep_status');
    const r = (s.querySelector('.box') ?? s).getBoundingClientRect();
    const css = getComputedStyle(s);
    return {
      box: { x: r.x, y: r.y, width: r.width, height: r.height },
      text: s.innerText,
      role: s.getAttribute('role'),
      color: css.color,
      background: css.backgroundColor,
      viewport: { width: innerWidth, height: innerHeight },
    };
  });
}

function insideViewport(m) {
  const { box: b, viewport: v } = m;
  return (
    (b.width > 0 && b.height > 0 && b.x >= 0 && b.y >= 0 && b.x + b.width <= v.width && b.y + b.height <= v.height) ||
    `box ${JSON.stringify(b)} in ${v.width}x${v.height}`
  );
}

// Relative luminance contrast of two CSS rgb() colours.
function contrast(a, b) {
  const lum = (c) => {
    const [r, g, bl] = c.match(/[\d.]+/g).slice(0, 3).map((v) => {
      const s = Number(v) / 255;
      return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

const wasmAsked = (seen) => seen.requests.some((p) => p.endsWith('.wasm'));

// ---- the test -----------------------------------------------------------------------------------
async function main() {
  const served = await serveDist('nowebgl');
  if (!served) return;
  const { server, base } = served;
  const t0 = Date.now();
  try {
    // -- WebGL turned off --
    const off = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS, ...NO_WEBGL] });
    console.log(`nowebgl: ${CHROMIUM} ${off.version()} ${NO_WEBGL.join(' ')}`);
    try {
      for (const colorScheme of ['dark', 'light']) {
        const context = await off.newContext({ viewport: VIEWPORT, colorScheme });
        const page = await context.newPage();
        const seen = watch(page, `no WebGL, ${colorScheme}`);
        await page.goto(`${base}/#lesson=circle&step=3`, { waitUntil: 'load' });
        const tag = `no WebGL (${colorScheme} scheme)`;
        if (colorScheme === 'dark') {
          await check(`${tag}: ${NO_WEBGL.join(' ')} leaves no webgl2 and no webgl context`, async () => {
            const [gl2, gl1] = await webglOf(page);
            return (!gl2 && !gl1) || `webgl2 ${gl2}, webgl ${gl1}`;
          });
        }
        let m = null;
        await check(`${tag}: the message is shown`, async () => {
          m = await messageOf(page);
        });
        if (m) {
          ok(`${tag}: the message is inside the window`, insideViewport(m) === true, insideViewport(m));
          ok(`${tag}: the message is an alert`, m.role === 'alert', `role=${m.role}`);
          const c = contrast(m.color, m.background);
          ok(`${tag}: the message is readable (contrast ${c.toFixed(1)}:1)`, c >= 7, `${m.color} on ${m.background}`);
          if (colorScheme === 'dark') {
            ok(`${tag}: it names WebGL 2`, /WebGL 2/.test(m.text), m.text.slice(0, 200));
            ok(`${tag}: it says how to turn on hardware acceleration (Chrome/Edge, Firefox)`,
              /hardware acceleration/i.test(m.text) && /Use graphics acceleration when available/.test(m.text) &&
                /Settings → General → Performance/.test(m.text), m.text.slice(0, 300));
            ok(`${tag}: it names about:config webgl.disabled`, /webgl\.disabled/.test(m.text), m.text.slice(0, 300));
            ok(`${tag}: it mentions graphics drivers`, /graphics drivers/i.test(m.text), m.text.slice(0, 300));
            ok(`${tag}: it points to the command line and the native app`,
              /cargo run --release/.test(m.text) && /pixelstep (trace|render)/.test(m.text), m.text.slice(-300));
          }
        }
        await page.waitForTimeout(500);
        ok(`${tag}: the wasm was not requested`, !wasmAsked(seen), seen.requests.join(' '));
        ok(`${tag}: pixelstep.js was not loaded either`, !seen.requests.some((p) => p.endsWith('/pixelstep.js')), seen.requests.join(' '));
        ok(`${tag}: no uncaught page errors`, seen.pageErrors.length === 0, seen.pageErrors.join(' | '));
        await page.screenshot({ path: path.join(SHOTS, colorScheme === 'dark' ? 'nowebgl.png' : 'nowebgl-light.png') });
        await context.close();
      }
      // A phone-sized window: the message fits its width and can be scrolled to its end.
      {
        const context = await off.newContext({ viewport: { width: 360, height: 640 }, isMobile: true, hasTouch: true });
        const page = await context.newPage();
        const seen = watch(page, 'no WebGL, phone');
        await page.goto(`${base}/`, { waitUntil: 'load' });
        await check('no WebGL (phone, 360x640): the message fits the width and scrolls to its end', async () => {
          const m = await messageOf(page);
          const end = await page.evaluate(() => {
            const s = document.getElementById('pixelstep_status');
            s.scrollTop = s.scrollHeight;
            const r = s.querySelector('.box').getBoundingClientRect();
            return r.bottom <= innerHeight + 1;
          });
          return (m.box.x >= 0 && m.box.x + m.box.width <= m.viewport.width && end) || `box ${JSON.stringify(m.box)}, end visible ${end}`;
        });
        await page.screenshot({ path: path.join(SHOTS, 'nowebgl-phone.png') });
        ok('no WebGL (phone): no uncaught page errors', seen.pageErrors.length === 0, seen.pageErrors.join(' | '));
        await context.close();
      }
    } finally {
      await off.close();
    }

    const on = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
    try {
      // -- WebGL for boot.js's scratch canvas but none for the app's: eframe fails after init()
      //    has resolved, and the failure main.rs writes into the status must stay visible --
      {
        const context = await on.newContext({ viewport: VIEWPORT });
        await context.addInitScript(() => {
          const get = HTMLCanvasElement.prototype.getContext;
          HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
            if (this.id === 'pixelstep_canvas' && /webgl/.test(kind)) return null;
            return get.call(this, kind, ...rest);
          };
        });
        const page = await context.newPage();
        const seen = watch(page, 'app canvas without WebGL');
        await page.goto(`${base}/#lesson=circle`, { waitUntil: 'load' });
        await check('the app fails to start after init(): its message stays on the page', async () => {
          await page.waitForFunction(() => /failed to start/.test(document.body.innerText), null, { timeout: TIMEOUT_MS });
          await page.waitForTimeout(1000);
          const m = await page.evaluate(() => {
            const s = [...document.querySelectorAll('.status')].find((e) => /failed to start/.test(e.innerText));
            const r = s?.getBoundingClientRect();
            return s && { text: s.innerText, width: r.width, height: r.height, visible: getComputedStyle(s).display !== 'none' };
          });
          return (m && m.visible && m.width > 0 && m.height > 0 && /WebGL/.test(m.text)) || JSON.stringify(m);
        });
        ok('the app fails to start after init(): no uncaught page errors', seen.pageErrors.length === 0, seen.pageErrors.join(' | '));
        await page.screenshot({ path: path.join(SHOTS, 'nowebgl-app-failed.png') });
        await context.close();
      }
      // -- WebGL on: the page starts as usual --
      {
        const context = await on.newContext({ viewport: VIEWPORT });
        const page = await context.newPage();
        const seen = watch(page, 'WebGL on');
        await page.goto(`${base}/#lesson=circle&step=3`, { waitUntil: 'load' });
        await check('WebGL on: the app starts (status gone, canvas sized, hash has at=)', async () => { await waitReady(page); });
        ok('WebGL on: the wasm was requested', wasmAsked(seen), seen.requests.join(' '));
        ok('WebGL on: no uncaught page errors', seen.pageErrors.length === 0, seen.pageErrors.join(' | '));
        ok('WebGL on: no console errors', seen.consoleErrors.length === 0, seen.consoleErrors.join(' | '));
        await context.close();
      }
    } finally {
      await on.close();
    }

    // -- WebGL 1 only: eframe 0.37 falls back to it (WebGlContextOption::BestFirst), so boot.js
    //    lets the app start, and it must --
    const gl1 = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS, ...WEBGL1_ONLY] });
    try {
      const context = await gl1.newContext({ viewport: VIEWPORT });
      const page = await context.newPage();
      const seen = watch(page, 'WebGL 1 only');
      await page.goto(`${base}/#lesson=circle&step=3`, { waitUntil: 'load' });
      await check(`WebGL 1 only (${WEBGL1_ONLY.join(' ')}): no webgl2 context, a webgl one`, async () => {
        const [g2, g1] = await webglOf(page);
        return (!g2 && g1) || `webgl2 ${g2}, webgl ${g1}`;
      });
      await check('WebGL 1 only: the app starts', async () => { await waitReady(page); });
      ok('WebGL 1 only: no uncaught page errors', seen.pageErrors.length === 0, seen.pageErrors.join(' | '));
      ok('WebGL 1 only: no console errors', seen.consoleErrors.length === 0, seen.consoleErrors.join(' | '));
      await page.screenshot({ path: path.join(SHOTS, 'nowebgl-webgl1.png') });
      await context.close();
    } finally {
      await gl1.close();
    }
  } finally {
    server.close();
  }
  console.log(`nowebgl: screenshots in ${SHOTS}, ${((Date.now() - t0) / 1000).toFixed(1)} s in the browser`);
}

await run('nowebgl', main);
