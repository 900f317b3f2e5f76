// Interactive speed in every lesson (issue 20), in headless Chromium: egui's CPU time per frame
// (eframe's own measure: the app's logic, tessellation and painting) while a student drags the
// lesson's first handle at its last step, and while they step with the arrow keys, at the
// default inputs and (where the lesson takes a screen size) on a 512 × 512 screen, and the time
// from navigation to the lesson's first frame. Prints a table: median and worst of each.
// Figures, not pass/fail on time: these machines are shared.
// The checks are that each lesson opens, that the drag moved its input and that frames were
// measured.
//
//   web/build.sh && node web/e2e/speed.mjs
//
// Env as e2e.mjs, and PIXELSTEP_SPEED_LESSONS (comma-separated ids) for some lessons only.
// Last line: "speed: N passed, M failed"; exit code 1 when M > 0.

import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, LESSONS, check, checkProblems, firstFrame, inputsOf, run, serveDist, waitReady, watch } from './harness.mjs';

const MOVES = 12;
const STEPS = 12;
const KEY_TIMEOUT_MS = 10_000;

const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
// The frames' CPU times since the last read (the app drains its log).
const frameTimes = async (page) => Array.from(await page.evaluate(async () => (await import('./pixelstep.js')).pixelstep_frame_times()));
const handlesOf = async (page) => {
  const flat = await page.evaluate(async () => Array.from((await import('./pixelstep.js')).pixelstep_handles()));
  const out = [];
  for (let i = 0; i + 1 < flat.length; i += 2) out.push([flat[i], flat[i + 1]]);
  return out;
};

const stats = (times) => {
  const sorted = [...times].sort((a, b) => a - b);
  return { median: sorted[Math.floor(sorted.length / 2)], worst: sorted[sorted.length - 1], n: sorted.length };
};
const fmt = (s) => (s ? `${s.median.toFixed(1).padStart(6)} ${s.worst.toFixed(1).padStart(6)}` : '     -      -');

// Drags the first handle toward the middle of the canvas, one move a frame, and gives the
// CPU times of the frames from the press to the frame after the release.
async function dragFirst(page) {
  for (let k = 0; k < 3; k++) await frame(page);
  const handles = await handlesOf(page);
  if (handles.length === 0) return null;
  const [x, y] = handles[0];
  const [dx, dy] = [Math.sign(500 - x) || 1, Math.sign(400 - y) || 1];
  await page.mouse.move(x, y);
  await frame(page);
  await frameTimes(page);
  await page.mouse.down();
  await frame(page);
  for (let k = 1; k <= MOVES; k++) {
    // A few points a frame, as a student moves a handle across the grid.
    await page.mouse.move(x + 6 * k * dx, y + 4 * k * dy);
    await frame(page);
  }
  await page.mouse.up();
  await frame(page);
  await frame(page);
  return frameTimes(page);
}

// Steps back and forth with the arrow keys around the middle, and gives the frames' times.
async function stepAround(page) {
  await page.locator('#pixelstep_canvas').focus();
  await frameTimes(page);
  for (let k = 0; k < STEPS; k++) {
    await page.keyboard.press(k % 4 < 2 ? 'ArrowLeft' : 'ArrowRight');
    await frame(page);
  }
  await frame(page);
  return frameTimes(page);
}

// Each lesson in a fresh browser context, so its first frame is timed with nothing cached.
async function measure(browser, base, id, extra, rows, label) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const problems = watch(page, `${label}`);
  try {
    await page.goto(`${base}/#lesson=${id}${extra}`, { waitUntil: 'commit' });
    const first = await firstFrame(page);
    if (!(await check(`${label}: opens`, () => waitReady(page, problems)))) return;
    // A lesson of a fixed size leaves the size out of its link: nothing more to measure.
    if (extra.includes('width=') && !(await page.evaluate(() => /[#&]width=512(&|$)/.test(location.hash)))) return;
    await page.locator('#pixelstep_canvas').focus();
    await page.keyboard.press('End');
    await page.waitForFunction(() => !/[#&]at=1(&|$)/.test(location.hash), null, { timeout: KEY_TIMEOUT_MS }).catch(() => {});
    const row = { label, first };
    await check(`${label}: a drag of its first handle moves an input; its frames are measured`, async () => {
      const before = await inputsOf(page);
      const times = await dragFirst(page);
      if (times === null) {
        row.drag = null;
        return true;
      }
      const after = await inputsOf(page);
      row.drag = stats(times);
      return (times.length >= MOVES && JSON.stringify(after) !== JSON.stringify(before)) || `${times.length} frames; inputs ${JSON.stringify(after)}`;
    });
    await check(`${label}: stepping is measured`, async () => {
      const times = await stepAround(page);
      row.step = stats(times);
      return times.length >= STEPS || `${times.length} frames`;
    });
    rows.push(row);
    checkProblems(label, problems);
  } finally {
    await context.close();
  }
}

async function main() {
  const served = await serveDist('speed');
  if (!served) return;
  const { server, base } = served;
  const only = process.env.PIXELSTEP_SPEED_LESSONS?.split(',');
  const lessons = only ? LESSONS.filter((l) => only.includes(l)) : LESSONS;
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  const t0 = Date.now();
  const rows = [];
  try {
    for (const id of lessons) {
      await measure(browser, base, id, '', rows, id);
    }
    // The largest screen a resizable lesson takes (the others ignore the size and say so in
    // their message, which is not a failure here).
    for (const id of lessons) {
      await measure(browser, base, id, '&width=512&height=512', rows, `${id} 512x512`);
    }
  } finally {
    await browser.close();
    server.close();
  }
  console.log('speed: egui CPU ms per frame in headless Chromium (median, worst), and ms from navigation to the first frame');
  console.log(`speed: ${'lesson'.padEnd(34)} ${'drag'.padStart(13)} ${'step'.padStart(13)} ${'first'.padStart(6)}`);
  for (const r of rows) {
    console.log(
      `speed: ${r.label.padEnd(34)} ${r.drag === null ? '   (no handle)' : fmt(r.drag)} ${fmt(r.step)} ${(r.first === null ? '–' : r.first.toFixed(0)).padStart(6)}`,
    );
  }
  console.log(`speed: ${((Date.now() - t0) / 1000).toFixed(1)} s in the browser`);
}

run('speed', main);
