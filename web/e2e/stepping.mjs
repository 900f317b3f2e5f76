// Stepping like a debugger in the browser (issue 19), as a student does it in headless Chromium:
// on the triangle fill, click line 15's number to set a breakpoint, run to it (Shift+→), step
// out of the span (↑: the next row), type a condition into the breakpoint's field, then click a
// pixel of the grid and a step in its list to jump to the step that wrote it; the link keeps
// the breakpoint. A ray lesson's pixel lists its rays. Screenshots with the pixel's list open
// at a desktop, a phone, a tablet and a projector (lecture mode) go to target/e2e/stepping-*.png,
// and the time a click on a pixel takes to list its steps is printed (a figure, not a check).
//
//   web/build.sh && node web/e2e/stepping.mjs
//
// Env as e2e.mjs. Last line: "stepping: N passed, M failed"; exit code 1 when M > 0.

import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, SHOTS, check, checkProblems, readUntil, run, serveDist, waitReady, watch } from './harness.mjs';

const WAIT_MS = 10_000;

// ---- page helpers -------------------------------------------------------------------------------
const fromPage = async (page, fn) =>
  JSON.parse((await page.evaluate(async (f) => (await import('./pixelstep.js'))[f](), fn)) || '{}');
const debug = (page) => fromPage(page, 'pixelstep_debug');
const layout = (page) => fromPage(page, 'pixelstep_layout');

// The centre of the place (or control) named `name` in the last frame, CSS pixels; waits for it.
async function placeAt(page, name) {
  const t0 = Date.now();
  for (;;) {
    const L = await layout(page);
    const p = [...(L.places ?? []), ...(L.controls ?? [])].find((c) => c.name === name);
    if (p) return [p.rect[0] + p.rect[2] / 2, p.rect[1] + p.rect[3] / 2];
    if (Date.now() - t0 > WAIT_MS) throw new Error(`no "${name}" on screen`);
    await page.waitForTimeout(100);
  }
}

// The centre of pixel (x, y) of the grid, from the grid's first and last pixels.
async function pixelAt(page, x, y) {
  const L = await layout(page);
  const corners = (L.places ?? []).filter((p) => p.name.startsWith('grid pixel '));
  const first = corners.find((p) => p.name === 'grid pixel 0 0');
  const last = corners.find((p) => p !== first);
  if (!first || !last) throw new Error('the grid\'s corner pixels are not in the layout');
  const [, , lx, ly] = last.name.split(' ').map(Number);
  const c = (p) => [p.rect[0] + p.rect[2] / 2, p.rect[1] + p.rect[3] / 2];
  const [a, b] = [c(first), c(last)];
  return [a[0] + ((b[0] - a[0]) * x) / lx, a[1] + ((b[1] - a[1]) * y) / ly];
}

// Waits until the debugger's state passes `test`, and gives it.
const until = (page, test, what) => readUntil(() => debug(page), test, what, WAIT_MS, 50);

async function main() {
  const served = await serveDist('stepping');
  if (!served) return;
  const { server, base } = served;
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    const problems = watch(page, 'stepping');
    await page.goto(`${base}/#lesson=triangle-fill&step=0`, { waitUntil: 'load' });
    if (!(await check('app starts on triangle-fill', () => waitReady(page, problems)))) return;

    await check('a click on line 15\'s number sets a breakpoint there, and the link keeps it', async () => {
      const at = await placeAt(page, 'line 15 number');
      await page.mouse.click(at[0], at[1]);
      const d = await until(page, (d) => d.bp === '15', 'the breakpoint');
      await page.waitForFunction(() => location.hash.includes('&bp=15'), null, { timeout: WAIT_MS });
      return d.hits.length > 10 || `only ${d.hits.length} stops`;
    });

    await check('Shift+→ runs to the first span\'s first pixel (step 10, line 15)', async () => {
      await page.keyboard.press('Shift+ArrowRight');
      const d = await until(page, (d) => d.line === 15, 'line 15');
      return d.step === 9 || `at step ${d.step + 1}`;
    });

    await check('↑ steps out of the span to the next row (step 16, line 6)', async () => {
      await page.keyboard.press('ArrowUp');
      const d = await until(page, (d) => d.line === 6, 'line 6');
      return d.step === 15 || `at step ${d.step + 1}`;
    });

    await check('↓ steps over the row to its loop\'s test (step 17, line 4)', async () => {
      await page.keyboard.press('ArrowDown');
      const d = await until(page, (d) => d.line === 4, 'line 4');
      return d.step === 16 || `at step ${d.step + 1}`;
    });

    await check('a condition typed into the breakpoint\'s field makes it stop less often', async () => {
      const before = (await debug(page)).hits.length;
      const at = await placeAt(page, 'condition 15');
      await page.mouse.click(at[0], at[1]);
      await page.keyboard.type('q_x > 10');
      await page.keyboard.press('Enter');
      const d = await until(page, (d) => d.bp === '15[q_x > 10]', 'the condition');
      if (!(d.hits.length > 0 && d.hits.length < before)) return `${d.hits.length} stops, ${before} before`;
      await page.keyboard.press('Shift+ArrowRight');
      const next = await until(page, (n) => n.step !== d.step, 'the next stop');
      return (next.line === 15 && d.hits.includes(next.step)) || JSON.stringify(next).slice(0, 200);
    });

    let writer = null;
    // (Triangle-fill's pixel (8, 5) is named by the step that writes it only: the steps after it,
    // where q has moved on, no longer show it.)
    await check('a click on a pixel lists the steps that wrote it or name it', async () => {
      const [x, y] = await pixelAt(page, 8, 5);
      const t0 = performance.now();
      await page.mouse.click(x, y);
      const d = await until(page, (d) => d.why && d.why.pixel[0] === 8 && d.why.pixel[1] === 5, 'the list for (8, 5)');
      console.log(`  stepping: the list for pixel (8, 5) of triangle-fill shown ${(performance.now() - t0).toFixed(0)} ms after the click`);
      writer = d.why.steps.find((s) => s[2] === 'writes it');
      return (writer && d.why.steps.every((s) => s[2] === 'writes it' || s[2].startsWith('names it'))) || JSON.stringify(d.why);
    });
    await page.screenshot({ path: path.join(SHOTS, 'stepping-desktop.png') });

    await check('a click on the writing step in the list goes there', async () => {
      if (!writer) return 'no writer';
      const at = await placeAt(page, `why step ${writer[0] + 1}`);
      await page.mouse.click(at[0], at[1]);
      const d = await until(page, (d) => d.step === writer[0], `step ${writer[0] + 1}`);
      return d.line === writer[1] || `line ${d.line}`;
    });

    await check('Escape closes the list', async () => {
      await page.keyboard.press('Escape');
      await until(page, (d) => d.why === null, 'the list to close');
      return true;
    });

    await check('in the ray tracer, a click on a pixel follows it and lists its rays', async () => {
      await page.goto(`${base}/#lesson=raytrace&step=0`, { waitUntil: 'load' });
      await page.reload();
      await waitReady(page, problems);
      const [x, y] = await pixelAt(page, 5, 4);
      await page.mouse.click(x, y);
      const d = await until(page, (d) => d.why && d.why.pixel[0] === 5 && d.why.pixel[1] === 4, 'the list for (5, 4)');
      await page.waitForFunction(() => location.hash.includes('px=5&py=4'), null, { timeout: WAIT_MS });
      const first = d.why.steps[0];
      return (first[0] === 0 && first[1] === 1) || JSON.stringify(d.why.steps.slice(0, 3));
    });
    checkProblems('stepping', problems);

    // The list open on other screens: a phone and a tablet (touch), a projector in lecture mode.
    for (const [name, size, touch, lecture] of [
      ['phone', { width: 390, height: 844 }, true, false],
      ['tablet', { width: 768, height: 1024 }, true, false],
      ['projector', { width: 1024, height: 768 }, false, true],
    ]) {
      const ctx = await browser.newContext({ viewport: size, hasTouch: touch, isMobile: touch, deviceScaleFactor: touch ? 2 : 1 });
      const p = await ctx.newPage();
      const seen = watch(p, `stepping ${name}`);
      await p.goto(`${base}/#lesson=zbuffer&step=246&bp=4${lecture ? '&lecture=1' : ''}`, { waitUntil: 'load' });
      if (await check(`${name}: zbuffer opens with a breakpoint on line 4`, () => waitReady(p, seen))) {
        await check(`${name}: a tap on pixel (10, 8) lists its nine steps`, async () => {
          const [x, y] = await pixelAt(p, 10, 8);
          if (touch) await p.touchscreen.tap(x, y);
          else await p.mouse.click(x, y);
          const d = await until(p, (d) => d.why && d.why.pixel[0] === 10, 'the list');
          return d.why.steps.length === 9 || JSON.stringify(d.why.steps);
        });
        await p.waitForTimeout(300);
        await p.screenshot({ path: path.join(SHOTS, `stepping-${name}.png`) });
        checkProblems(`stepping ${name}`, seen);
      }
      await ctx.close();
    }
  } finally {
    await browser.close();
    server.close();
  }
}

run('stepping', main);
