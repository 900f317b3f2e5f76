// End-to-end test of the web build (dist/) in headless Chromium, driven by playwright-core.
//
//   web/build.sh && node web/e2e/e2e.mjs
//
// Serves dist/ itself on 127.0.0.1 (a free port), loads the app, steps through a lesson with the
// keyboard and checks the URL hash the app keeps up to date. Screenshots go to target/e2e/.
// Env: PIXELSTEP_ROOT (project dir; default two levels up), PIXELSTEP_DIST (default $ROOT/dist),
// CHROMIUM (default /usr/bin/chromium).
// Last line: "e2e: N passed, M failed"; exit code 1 when M > 0.

import zlib from 'node:zlib';
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, SHOTS, check, checkProblems, inputsChange, inputsOf, ok, run, serveDist, waitReady, watch, LESSONS } from './harness.mjs';

const KEY_TIMEOUT_MS = 10_000;
// Every lesson id (`pixelstep list`); the first one gets the keyboard walk-through.

// Lessons where a click picks the pixel to follow (the grid's left part is their image there).
const PICKS = ['raytrace', 'global-illumination', 'photon-map'];





// ---- page helpers -------------------------------------------------------------------------------
const hashParam = (page, key) =>
  page.evaluate((k) => new URLSearchParams(location.hash.slice(1)).get(k), key);
// The step the app's link shows, counted from 0 as the tests count (the link says `at=`,
// counted from 1 as the screen is).
const stepOf = async (page) => {
  const s = await hashParam(page, 'at');
  return s === null ? NaN : Number(s) - 1;
};

// Open the top bar's Export menu (where it sits for dda-line at 1280 px), click its item at
// height `y`, and return the download that starts.
async function exported(page, y) {
  await page.mouse.click(922, 16);
  await page.waitForTimeout(300);
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: KEY_TIMEOUT_MS }),
    page.mouse.click(950, y),
  ]);
  return download;
}

// Press a key and wait until the hash's step differs from the step before the press.
async function pressAndWait(page, key) {
  const before = await stepOf(page);
  await page.keyboard.press(key);
  await page.waitForFunction(
    (b) => {
      const s = new URLSearchParams(location.hash.slice(1)).get('at');
      return s !== null && Number(s) - 1 !== b;
    },
    before,
    { timeout: KEY_TIMEOUT_MS, polling: 50 },
  );
  return stepOf(page);
}

// The colours of a PNG screenshot (8-bit RGB or RGBA, not interlaced, as Chromium writes
// them), sampled every `every` pixels each way: a frame that stays blank has one or two.
function sampledColours(png, every = 8) {
  let at = 8;
  let width = 0;
  let height = 0;
  let channels = 0;
  const idat = [];
  while (at < png.length) {
    const len = png.readUInt32BE(at);
    const type = png.toString('latin1', at + 4, at + 8);
    const data = png.subarray(at + 8, at + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error('not an 8-bit non-interlaced PNG');
      channels = { 2: 3, 6: 4 }[data[9]];
      if (!channels) throw new Error(`PNG colour type ${data[9]}`);
    }
    if (type === 'IDAT') idat.push(data);
    at += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = [];
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? line[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let add = 0;
      if (filter === 1) add = a;
      else if (filter === 2) add = b;
      else if (filter === 3) add = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        add = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = (line[i] + add) & 255;
    }
    rows.push(line);
    prev = line;
  }
  const seen = new Set();
  for (let y = 0; y < height; y += every) {
    for (let x = 0; x < width; x += every) {
      const i = x * channels;
      seen.add((rows[y][i] << 16) | (rows[y][i + 1] << 8) | rows[y][i + 2]);
    }
  }
  return seen.size;
}

// Fails when the page's frame is blank (one flat colour or two): returns the screenshot.
async function notBlank(page, label, file) {
  const png = await page.screenshot(file ? { path: file } : {});
  const colours = sampledColours(png);
  ok(`${label}: the frame is drawn (${colours} colours sampled)`, colours >= 12, `${colours} colours`);
  return png;
}

// The handles the app drew in its last frame, as [[x, y], …] in CSS pixels.
async function handlesOf(page) {
  const flat = await page.evaluate(async () => Array.from((await import('./pixelstep.js')).pixelstep_handles()));
  const out = [];
  for (let i = 0; i + 1 < flat.length; i += 2) out.push([flat[i], flat[i + 1]]);
  return out;
}

// The hash without its step (the inputs and the view).
async function focusCanvas(page) {
  const canvas = page.locator('#pixelstep_canvas');
  await canvas.focus();
  const active = await page.evaluate(() => document.activeElement?.id ?? null);
  if (active !== 'pixelstep_canvas') throw new Error(`focused element is ${active}`);
}

// The tour of one lesson (already open and at its last step): drag an input, lecture mode on
// and off, the panels hidden and shown, the quiz on and off, and the link opened afresh with
// the dark theme and snapping: the frame is drawn after each, and the link keeps up.
async function tour(page, id, base, context) {
  // The handles are where the last frame drew them: let the frames after End (the side panel
  // may widen with the last step's variables, which moves the canvas) settle first.
  for (let k = 0; k < 3; k++) {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  }
  const handles = await handlesOf(page);
  if (handles.length > 0) {
    await check(`${id}: dragging a handle changes the inputs in the link`, async () => {
      const before = await inputsOf(page);
      // Toward the middle of the grid (a handle on its edge dragged outward stays clamped),
      // one move a frame: a press and a release seen in the same frame are a click, not a drag.
      const [x, y] = handles[0];
      const [dx, dy] = [Math.sign(400 - x) || 1, Math.sign(400 - y) || 1];
      const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      await page.mouse.move(x, y);
      await frame();
      await page.mouse.down();
      await frame();
      for (let k = 1; k <= 6; k++) {
        await page.mouse.move(x + 8 * k * dx, y + 5 * k * dy);
        await frame();
      }
      await page.mouse.up();
      await inputsChange(page, before, KEY_TIMEOUT_MS);
      return true;
    });
  } else {
    console.log(`  e2e: ${id} draws no handle on its canvas`);
  }
  await page.locator('#pixelstep_canvas').focus();
  for (const [key, param, value] of [['l', 'lecture', '1'], ['q', 'quiz', '1']]) {
    await check(`${id}: ${key.toUpperCase()} turns ${param} on and off`, async () => {
      await page.keyboard.press(key);
      await page.waitForFunction((p) => new URLSearchParams(location.hash.slice(1)).get(p) === '1', param, { timeout: KEY_TIMEOUT_MS });
      await notBlank(page, `${id}: ${param} on`);
      await page.keyboard.press(key);
      await page.waitForFunction((p) => new URLSearchParams(location.hash.slice(1)).get(p) === null, param, { timeout: KEY_TIMEOUT_MS });
      return value === '1';
    });
  }
  await page.keyboard.press('h');
  await page.waitForTimeout(150);
  await notBlank(page, `${id}: panels hidden`);
  await page.keyboard.press('h');
  await check(`${id}: its link opens afresh in the dark theme, snapping, at the same step`, async () => {
    const hash = await page.evaluate(() => location.hash.slice(1));
    const other = await context.newPage();
    const problems = watch(other, `${id} link`);
    await other.goto(`${base}/#${hash}&theme=dark&snap=1`, { waitUntil: 'load' });
    await waitReady(other, problems);
    const q = await other.evaluate(() => Object.fromEntries(new URLSearchParams(location.hash.slice(1))));
    const want = Object.fromEntries(new URLSearchParams(hash));
    const same = Object.entries(want).every(([k, v]) => q[k] === v);
    await notBlank(other, `${id}: the link opened afresh`);
    checkProblems(`${id} link`, problems);
    await other.close();
    return (same && q.theme === 'dark' && q.snap === '1') || `${JSON.stringify(q)} vs ${hash}`;
  });
}

// ---- the test -----------------------------------------------------------------------------------
async function main() {
  const served = await serveDist('e2e');
  if (!served) return;
  const { server, base } = served;

  const t0 = Date.now();
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  console.log(`e2e: ${CHROMIUM} ${browser.version()}`);
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });

    // -- dda-line: load, step with the keyboard --
    {
      const page = await context.newPage();
      const problems = watch(page, 'dda-line');
      const url = `${base}/#lesson=dda-line&x0=1.5&y0=2.25&x1=17.5&y1=9&step=0`;
      await page.goto(url, { waitUntil: 'load' });
      const ready = await check('dda-line: app starts (init done, canvas sized, hash has at=)', async () => {
        await waitReady(page, problems);
        const w = await page.evaluate(() => { const c = document.getElementById("pixelstep_canvas"); return `${c.width}x${c.height}`; });
        console.log(`  e2e: ready after ${Date.now() - t0} ms, canvas buffer ${w}, hash ${await page.evaluate(() => location.hash)}`);
      });
      if (ready) {
        await check('dda-line: hash keeps lesson=dda-line', async () => {
          const l = await hashParam(page, 'lesson');
          return l === 'dda-line' || `lesson=${l}`;
        });
        await check('dda-line: starts at step 0', async () => {
          const s = await stepOf(page);
          return s === 0 || `step=${s}`;
        });
        await check('dda-line: canvas fills the window', async () => {
          const r = await page.locator('#pixelstep_canvas').boundingBox();
          return (r && r.width === 1280 && r.height === 800) || `canvas box ${JSON.stringify(r)}`;
        });
        await check('dda-line: canvas focused', () => focusCanvas(page));
        for (let i = 1; i <= 3; i++) {
          await check(`dda-line: ArrowRight #${i} -> step ${i}`, async () => {
            const s = await pressAndWait(page, 'ArrowRight');
            return s === i || `step=${s}`;
          });
        }
        await check('dda-line: step == 3 after 3 x ArrowRight', async () => {
          const s = await stepOf(page);
          return s === 3 || `step=${s}`;
        });
        await check('dda-line: ArrowLeft -> step 2', async () => {
          const s = await pressAndWait(page, 'ArrowLeft');
          return s === 2 || `step=${s}`;
        });
        await check('dda-line: End -> last step (> 3)', async () => {
          const s = await pressAndWait(page, 'End');
          return s > 3 || `step=${s}`;
        });
        await check('dda-line: Home -> step 0', async () => {
          const s = await pressAndWait(page, 'Home');
          return s === 0 || `step=${s}`;
        });
        await check('dda-line: the live region reads the step out', async () => {
          const text = await page.evaluate(() => document.getElementById('pixelstep_live')?.textContent ?? '');
          return /^Step 1 of \d+, line \d+/.test(text) || `live region: "${text}"`;
        });
        await check('dda-line: Export > This step as SVG downloads the figure', async () => {
          const download = await exported(page, 45);
          const name = download.suggestedFilename();
          const text = fs.readFileSync(await download.path(), 'utf8');
          return (name === 'pixelstep-dda-line-step1.svg' && text.startsWith('<svg') && text.includes('Step 1 of')) ||
            `${name}: ${text.slice(0, 80)}`;
        });
        await check('dda-line: Export > This step as PNG downloads a picture of the right size', async () => {
          const download = await exported(page, 67);
          const name = download.suggestedFilename();
          const bytes = fs.readFileSync(await download.path());
          const magic = bytes.subarray(0, 8).toString('hex') === '89504e470d0a1a0a';
          // IHDR: width and height, big-endian, at bytes 16..24. 24 × 16 pixels of 24 units
          // with 36 units of room each side, 2 image pixels a unit: 1296 wide.
          const width = bytes.readUInt32BE(16);
          const height = bytes.readUInt32BE(20);
          return (name === 'pixelstep-dda-line-step1.png' && magic && width === 1296 && height > 912) ||
            `${name}: magic ${magic}, ${width} x ${height}`;
        });
        // The ray tracer's speed in wasm, for the README (a figure, never a pass/fail).
        await check('raytrace: a 320x240 frame renders in wasm', async () => {
          const ms = await page.evaluate(async () => {
            const m = await import('./pixelstep.js');
            const t = [];
            for (let i = 0; i < 5; i++) t.push(m.pixelstep_frame_ms(320, 240));
            t.sort((a, b) => a - b);
            return t[2];
          });
          console.log(`  e2e: speed: raytrace 320x240 frame in wasm, median of 5: ${ms.toFixed(1)} ms (${(1000 / ms).toFixed(0)} frames/s)`);
          return Number.isFinite(ms) || `got ${ms}`;
        });
      }
      await page.screenshot({ path: path.join(SHOTS, 'dda-line.png') });
      checkProblems('dda-line', problems);
      await page.close();
    }

    // -- embed mode: only the canvas and the timeline, and the link keeps embed=1 --
    {
      const page = await context.newPage();
      const problems = watch(page, 'embed');
      await page.goto(`${base}/#lesson=circle&embed=1&theme=dark&step=5`, { waitUntil: 'load' });
      if (await check('embed: app starts', () => waitReady(page, problems))) {
        await check('embed: the link keeps embed=1, theme=dark and step 5', async () => {
          const h = await page.evaluate(() => location.hash);
          return (/[#&]embed=1/.test(h) && /[#&]theme=dark/.test(h) && /[#&]at=6(&|$)/.test(h)) || h;
        });
      }
      await page.screenshot({ path: path.join(SHOTS, 'embed.png') });
      checkProblems('embed', problems);
      await page.close();
    }

    // -- a lecture deck: past the last step PageDown opens the next view --
    {
      const page = await context.newPage();
      const problems = watch(page, 'deck');
      const enc = (l) => l.replace(/%/g, '%25').replace(/&/g, '%26').replace(/=/g, '%3D');
      const deck = `${enc('lesson=circle&r=3&step=0')}%7C${enc('lesson=dda-line&step=0')}`;
      await page.goto(`${base}/#lesson=circle&r=3&step=0&lecture=1&deck=${deck}&slide=1`, { waitUntil: 'load' });
      if (await check('deck: app starts in lecture mode on slide 1', () => waitReady(page, problems))) {
        await check('deck: End, then PageDown opens slide 2 (dda-line), still in lecture mode', async () => {
          await focusCanvas(page);
          await page.keyboard.press('End');
          await page.waitForTimeout(300);
          await page.keyboard.press('PageDown');
          await page.waitForFunction(() => /[#&]slide=2(&|$)/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
          const h = await page.evaluate(() => location.hash);
          return (h.startsWith('#lesson=dda-line') && /[#&]lecture=1/.test(h)) || h;
        });
        await check('deck: the link stays put (no reload loop)', async () => {
          const a = await page.evaluate(() => location.hash);
          await page.waitForTimeout(500);
          const b = await page.evaluate(() => location.hash);
          return a === b || `${a} then ${b}`;
        });
      }
      await page.screenshot({ path: path.join(SHOTS, 'deck.png') });
      checkProblems('deck', problems);
      await page.close();
    }

    // -- lecture mode: the L key turns it on and off, and the link says so --
    {
      const page = await context.newPage();
      const problems = watch(page, 'lecture');
      await page.goto(`${base}/#lesson=circle&step=9`, { waitUntil: 'load' });
      if (await check('lecture: app starts', () => waitReady(page, problems))) {
        await check('lecture: L turns lecture mode on (lecture=1 in the link)', async () => {
          await focusCanvas(page);
          await page.keyboard.press('l');
          await page.waitForFunction(() => /[#&]lecture=1(&|$)/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
          return true;
        });
        await page.waitForTimeout(400);
        await page.screenshot({ path: path.join(SHOTS, 'lecture.png') });
        await check('lecture: L again turns it off, at the same step', async () => {
          await page.keyboard.press('l');
          await page.waitForFunction(() => !/[#&]lecture=1/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
          const h = await page.evaluate(() => location.hash);
          return /[#&]at=10(&|$)/.test(h) || h;
        });
      }
      checkProblems('lecture', problems);
      await page.close();
    }

    // -- a 512 × 512 grid: egui's CPU time per frame while the timeline jumps (a figure) --
    {
      const page = await context.newPage();
      const problems = watch(page, 'large grid');
      await page.goto(`${base}/#lesson=triangle-fill&x0=10&y0=10&x1=500&y1=60&x2=250&y2=500&width=512&height=512&step=0`, { waitUntil: 'load' });
      if (await check('large grid: a 512 x 512 triangle-fill opens', () => waitReady(page, problems))) {
        await check('large grid: End and Home redraw it; egui frame CPU time printed', async () => {
          await focusCanvas(page);
          const times = [];
          for (let k = 0; k < 20; k++) {
            await page.keyboard.press(k % 2 === 0 ? 'End' : 'Home');
            await page.waitForTimeout(120);
            times.push(await page.evaluate(async () => (await import('./pixelstep.js')).pixelstep_last_frame_cpu_ms()));
          }
          const sorted = [...times].sort((a, b) => a - b);
          const median = sorted[Math.floor(sorted.length / 2)];
          console.log(`  e2e: large grid: 512x512 triangle-fill, jumping between its first and last step: egui frame CPU median ${median.toFixed(1)} ms, worst ${sorted[sorted.length - 1].toFixed(1)} ms`);
          const h = await page.evaluate(() => location.hash);
          return (Number.isFinite(median) && median > 0 && /[#&]at=1(&|$)/.test(h)) || `median ${median}, ${h}`;
        });
      }
      await page.screenshot({ path: path.join(SHOTS, 'large-grid.png') });
      // Zoomed in with the wheel, then panned by a drag on the grid (one pointer move a frame):
      // the link keeps the zoom, and the frame time while panning is printed.
      const zoomOf = () => page.evaluate(() => {
        const m = /[#&]zoom=([^&]*)/.exec(location.hash);
        return m ? m[1].split(',').map(Number) : null;
      });
      const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      await check('large grid: the wheel zooms in about the pointer', async () => {
        // At the last step, so that the pixels panned over are the whole triangle.
        await focusCanvas(page);
        await page.keyboard.press('End');
        await page.waitForFunction(() => !/[#&]at=1(&|$)/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
        await page.mouse.move(300, 400);
        for (let k = 0; k < 8; k++) {
          await page.mouse.wheel(0, -100);
          await frame();
        }
        await page.waitForFunction(() => /[#&]zoom=/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
        const z = await zoomOf();
        return (z && z[0] > 4 && z[1] < 255.5 && z[2] < 255.5) || `zoom ${z}`;
      });
      await check('large grid: a drag pans the zoomed grid; egui frame CPU time printed', async () => {
        const before = await zoomOf();
        const times = [];
        await page.mouse.move(300, 400);
        await page.mouse.down();
        for (let k = 1; k <= 30; k++) {
          await page.mouse.move(300 + 6 * k, 400 - 3 * k);
          await frame();
          times.push(await page.evaluate(async () => (await import('./pixelstep.js')).pixelstep_last_frame_cpu_ms()));
        }
        await page.mouse.up();
        await frame();
        const after = await zoomOf();
        const sorted = [...times].sort((a, b) => a - b);
        const median = sorted[Math.floor(sorted.length / 2)];
        console.log(`  e2e: large grid: 512x512 triangle-fill zoomed in ${after?.[0]}x, panning: egui frame CPU median ${median.toFixed(1)} ms, worst ${sorted[sorted.length - 1].toFixed(1)} ms`);
        // Dragged right and up: the view moved to what is left of and below it.
        return (before && after && after[1] < before[1] && after[2] < before[2] && after[0] === before[0]) || `${before} -> ${after}`;
      });
      await page.screenshot({ path: path.join(SHOTS, 'large-grid-zoomed.png') });
      await check('large grid: 0 shows the whole grid again', async () => {
        await focusCanvas(page);
        await page.keyboard.press('0');
        await page.waitForFunction(() => !/[#&]zoom=/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
        return true;
      });
      checkProblems('large grid', problems);
      await page.close();
    }

    // -- quiz: the timeline holds before the `if P > 0` until it is answered --
    {
      const page = await context.newPage();
      const problems = watch(page, 'quiz');
      await page.goto(`${base}/#lesson=circle&quiz=1&practice=2&step=8`, { waitUntil: 'load' });
      if (await check('quiz: app starts with the quiz on and a practice seed', () => waitReady(page, problems))) {
        await check('quiz: the link keeps quiz=1 and practice=2', async () => {
          const h = await page.evaluate(() => location.hash);
          return (/[#&]quiz=1(&|$)/.test(h) && /[#&]practice=2(&|$)/.test(h)) || h;
        });
        await check('quiz: → is held before a question (the step stays put)', async () => {
          await focusCanvas(page);
          const before = await stepOf(page);
          for (let i = 0; i < 3; i++) {
            await page.keyboard.press('ArrowRight');
            await page.waitForTimeout(200);
          }
          const after = await stepOf(page);
          return (after - before <= 2) || `moved from ${before} to ${after}`;
        });
      }
      await page.screenshot({ path: path.join(SHOTS, 'quiz.png') });
      checkProblems('quiz', problems);
      await page.close();
    }

    // -- side by side: Algorithm 1.3 as printed beside the corrected listing, one timeline --
    {
      const page = await context.newPage();
      const problems = watch(page, 'compare');
      await page.goto(`${base}/#lesson=circle&r=6&variant=interior&listing=printed&vs=circle&vs.listing=corrected&step=0`, { waitUntil: 'load' });
      if (await check('compare: app starts with a lesson beside', () => waitReady(page, problems))) {
        await check('compare: End keeps vs=circle in the link and reaches the last position', async () => {
          await focusCanvas(page);
          await page.keyboard.press('End');
          await page.waitForFunction(() => !/[#&]at=1(&|$)/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
          const h = await page.evaluate(() => location.hash);
          return (/[#&]vs=circle(&|$)/.test(h) && /[#&]vs\.listing=corrected(&|$)/.test(h)) || h;
        });
        await check('compare: the live region reads both sides', async () => {
          const text = await page.evaluate(() => document.getElementById('pixelstep_live')?.textContent ?? '');
          return (/^Left.*: Step \d+ of \d+/.test(text) && /Right.*: Step \d+ of \d+/.test(text)) || `live region: "${text}"`;
        });
      }
      await page.screenshot({ path: path.join(SHOTS, 'compare.png') });
      checkProblems('compare', problems);
      await page.close();
    }

    // -- every other lesson: the hash chooses it at start; step once; no console errors --
    for (const id of LESSONS.filter((l) => l !== 'dda-line')) {
      const page = await context.newPage();
      const problems = watch(page, id);
      await page.goto(`${base}/#lesson=${id}`, { waitUntil: 'load' });
      const ready = await check(`${id}: app starts (init done, canvas sized, hash has at=)`, () => waitReady(page, problems));
      if (ready) {
        await check(`${id}: hash says lesson=${id}`, async () => {
          const l = await hashParam(page, 'lesson');
          return l === id || `hash ${await page.evaluate(() => location.hash)}`;
        });
        await page.locator('#pixelstep_canvas').focus();
        await page.keyboard.press('End');
        await check(`${id}: End reaches a later step`, async () => {
          await page.waitForFunction(() => /[#&]at=([2-9]|[1-9][0-9])/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS });
          return true;
        });
        if (PICKS.includes(id)) {
          // A click on the image (left part of the grid) picks the pixel to follow.
          await check(`${id}: a click on the image picks another pixel`, async () => {
            const before = `${await hashParam(page, 'px')},${await hashParam(page, 'py')}`;
            await page.mouse.click(300, 500);
            await page.waitForFunction(
              (b) => {
                const q = new URLSearchParams(location.hash.slice(1));
                return `${q.get('px')},${q.get('py')}` !== b;
              },
              before,
              { timeout: KEY_TIMEOUT_MS },
            );
            return true;
          });
        }
      }
      if (ready) await tour(page, id, base, context);
      await notBlank(page, `${id}: at the end of the tour`, path.join(SHOTS, `${id}.png`));
      checkProblems(id, problems);
      await page.close();
    }
    await context.close();

    // -- the Content-Security-Policy: no eval, no request to another site --
    {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      const problems = watch(page, 'csp');
      await page.goto(`${base}/#lesson=circle`, { waitUntil: 'load' });
      if (await check('csp: app starts under its policy', () => waitReady(page, problems))) {
        await check('csp: index.html carries a policy without unsafe-eval or unsafe-inline', async () => {
          const policy = await page.evaluate(
            () => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.content ?? '',
          );
          return (/script-src 'self' 'wasm-unsafe-eval'/.test(policy) && !/unsafe-(eval|inline)'/.test(policy.replace("'wasm-unsafe-eval'", ''))) || policy;
        });
        // What the policy refuses, it reports: the watcher must not count these as the app's.
        page.removeAllListeners('console');
        // (eval itself cannot be tried from here: code the test runs through DevTools is let
        // past 'unsafe-eval'. The policy above has no 'unsafe-eval', and inline code, which
        // the page can be made to run, is refused:)
        await check('csp: an inline script is refused', async () => {
          const r = await page.evaluate(() => {
            return new Promise((resolve) => {
              document.addEventListener('securitypolicyviolation', (e) => resolve(`refused by ${e.effectiveDirective}`), { once: true });
              const s = document.createElement('script');
              s.textContent = 'window.__inlineRan = true;';
              document.head.appendChild(s);
              setTimeout(() => resolve(window.__inlineRan ? 'inline script ran' : 'no violation reported'), 3000);
            });
          });
          return r === 'refused by script-src-elem' || r;
        });
        await check('csp: a request to another site is refused', async () => {
          const r = await page.evaluate(() => {
            return new Promise((resolve) => {
              document.addEventListener('securitypolicyviolation', (e) => resolve(`refused by ${e.effectiveDirective}`), { once: true });
              fetch('https://example.com/').then(() => resolve('fetched'), () => {});
              setTimeout(() => resolve('no violation reported'), 5000);
            });
          });
          return r === 'refused by connect-src' || r;
        });
      }
      ok('csp: no page errors', problems.page.length === 0, problems.page.join(' | '));
      await page.close();
    }

    // -- a panic shows a message over the canvas; a reload brings the app back --
    {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      const problems = watch(page, 'panic');
      await page.goto(`${base}/#lesson=bresenham&step=3`, { waitUntil: 'load' });
      if (await check('panic: app starts', () => waitReady(page, problems))) {
        // The panic is logged as an error, on purpose: stop counting those.
        page.removeAllListeners('console');
        page.removeAllListeners('pageerror');
        await page.evaluate(async () => {
          try {
            (await import('./pixelstep.js')).pixelstep_test_panic();
          } catch (e) {
            // The wasm traps after the hook has run: expected.
          }
        });
        await check('panic: the message is shown over the canvas, with what to report', async () => {
          await page.waitForSelector('#pixelstep_panic', { timeout: KEY_TIMEOUT_MS });
          const text = await page.textContent('#pixelstep_panic');
          return (
            (text.includes('pixelstep stopped because of a bug') &&
              text.includes('pixelstep_test_panic') &&
              text.includes('lesson=bresenham') &&
              text.includes('Reload this view')) ||
            text
          );
        });
        await page.screenshot({ path: path.join(SHOTS, 'panic.png') });
        const again = watch(page, 'after the panic');
        await page.click('#pixelstep_panic [data-action="reload"]');
        await check('panic: Reload this view brings the app back on the same link', async () => {
          await waitReady(page, again);
          const gone = (await page.$('#pixelstep_panic')) === null;
          const l = await hashParam(page, 'lesson');
          return (gone && l === 'bresenham') || `overlay gone: ${gone}, lesson ${l}`;
        });
        await notBlank(page, 'panic: after the reload');
        checkProblems('after the panic', again);
      }
      await page.close();
    }

    // -- offline: after one visit the service worker serves the app with the network off --
    {
      const offline = await browser.newContext({ viewport: { width: 1280, height: 800 } });
      const page = await offline.newPage();
      const problems = watch(page, 'offline');
      await page.goto(`${base}/#lesson=triangle-fill&step=4`, { waitUntil: 'load' });
      if (await check('offline: app starts online', () => waitReady(page, problems))) {
        await check('offline: the service worker takes control', async () => {
          await page.evaluate(async () => {
            await navigator.serviceWorker.ready;
            if (!navigator.serviceWorker.controller) {
              await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
            }
          });
          return true;
        });
        await offline.setOffline(true);
        await page.reload({ waitUntil: 'load' });
        await check('offline: the app starts again with the network off', () => waitReady(page, problems));
        await check('offline: the link still says step 4', async () => {
          const s = await stepOf(page);
          return s === 4 || `step=${s}`;
        });
        await offline.setOffline(false);
      }
      await page.screenshot({ path: path.join(SHOTS, 'offline.png') });
      checkProblems('offline', problems);
      await offline.close();
    }
  } finally {
    await browser.close();
    server.close();
  }
  console.log(`e2e: screenshots in ${SHOTS}, ${((Date.now() - t0) / 1000).toFixed(1)} s in the browser`);
}

await run('e2e', main);
