// Your code in the browser (issue 18), driven as a student drives it in headless Chromium: open
// Your code on dda-line, type the booklet's DDA into the editor, run it (in the script worker),
// read the verdict; break one line (`<` to `<=`), set x1 = 17, run again and read the first
// difference with both timelines there; reload and find the code again (from the link and from
// local storage); a script that never ends stops with its line while the page keeps stepping.
// The script module is not loaded before Your code is opened. Screenshots of the correct and
// the wrong DDA at a phone, a tablet, a projector (lecture mode) and a desktop go to
// target/e2e/yours-<size>-<right|wrong>.png.
//
//   web/build.sh && node web/e2e/your_code.mjs
//
// Env as e2e.mjs. Last line: "your code: N passed, M failed"; exit code 1 when M > 0.

import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, ROOT, SHOTS, check, checkProblems, ok, readUntil, run, serveDist, waitReady, watch } from './harness.mjs';

const RUN_TIMEOUT_MS = 30_000;
const SOLUTION = fs.readFileSync(path.join(ROOT, 'src/student/solutions/dda-line.rhai'), 'utf8');
const BROKEN = SOLUTION.replace('while q[i] < end {', 'while q[i] <= end {');

// ---- page helpers -------------------------------------------------------------------------------
const yours = async (page) =>
  JSON.parse((await page.evaluate(async () => (await import('./pixelstep.js')).pixelstep_your_code())) || '{}');
const layout = async (page) =>
  JSON.parse((await page.evaluate(async () => (await import('./pixelstep.js')).pixelstep_layout())) || '{}');

// The centre of the control named `name` in the last frame (CSS pixels), or null.
async function controlAt(page, name) {
  const c = (await layout(page)).controls?.find((k) => k.name === name && k.enabled);
  return c ? [c.rect[0] + c.rect[2] / 2, c.rect[1] + c.rect[3] / 2] : null;
}

async function clickControl(page, name) {
  let at = null;
  for (let i = 0; i < 50 && !at; i++) {
    at = await controlAt(page, name);
    if (!at) await page.waitForTimeout(100);
  }
  if (!at) throw new Error(`no control "${name}" on screen`);
  await page.mouse.click(at[0], at[1]);
  return at;
}

// Waits until Your code's state passes `test`, and gives it.
const until = (page, test, what) => readUntil(() => yours(page), test, what, RUN_TIMEOUT_MS);

// Clicks into the editor until the app says a text field has the keyboard: a click on a page
// that has just lost the keyboard elsewhere (a button, the worker's reply) can land before
// egui gives the editor the focus, and what is typed then goes nowhere.
async function focusEditor(page) {
  let at = null;
  for (let k = 0; k < 4; k++) {
    at = await clickControl(page, 'Your code editor');
    try {
      await readUntil(() => yours(page), (s) => s.typing, 'the editor to take the keyboard', 2000);
      if (k > 0) console.log(`  (the editor took the keyboard at click ${k + 1})`);
      return at;
    } catch {
      // Clicked again, where the editor is now.
    }
  }
  throw new Error(`the editor did not take the keyboard after 4 clicks (the last at ${at})`);
}

// Waits until the editor's code passes `test` (text typed and keys pressed can reach egui in
// different frames, on different paths: each is waited for before the next).
async function codeUntil(page, test, what) {
  return (await until(page, (s) => typeof s.code === 'string' && test(s.code), what)).code;
}

// Replaces the editor's text by typing `code` into it, line by line (egui indents nothing
// itself, so the lines go in as they are).
async function typeCode(page, code) {
  await focusEditor(page);
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Delete');
  await codeUntil(page, (c) => c === '', 'the editor to empty');
  const lines = code.replace(/\n$/, '').split('\n');
  let typed = '';
  for (const [k, line] of lines.entries()) {
    // The first line key by key, as a student types (the app's own keys, such as L for
    // lecture mode, must not fire in the editor); the rest as text.
    if (k === 0) await page.keyboard.type(line);
    else if (line) await page.keyboard.insertText(line);
    typed += line;
    await codeUntil(page, (c) => c === typed, `line ${k + 1} typed`);
    if (k + 1 < lines.length) {
      await page.keyboard.press('Enter');
      typed += '\n';
      await codeUntil(page, (c) => c === typed, `the end of line ${k + 1}`);
    }
  }
}

// Which of the page's requests were for the script module.
const scriptRequests = (requests) => requests.filter((u) => /pixelstep-script|script-worker/.test(u));

async function main() {
  const served = await serveDist('your code');
  if (!served) return;
  const { server, base } = served;
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  const t0 = Date.now();
  try {
    // Wide, so that no line of the solution wraps in the editor (the arrow keys move by row).
    const context = await browser.newContext({ viewport: { width: 1920, height: 1080 } });
    const page = await context.newPage();
    const problems = watch(page, 'your code');
    const requests = [];
    page.on('request', (r) => requests.push(r.url()));
    await page.goto(`${base}/#lesson=dda-line&step=0`, { waitUntil: 'load' });
    if (!(await check('app starts on dda-line', () => waitReady(page, problems)))) return;
    await page.waitForTimeout(500);
    ok('the first load does not fetch the script module', scriptRequests(requests).length === 0, scriptRequests(requests).join(' '));

    await check('the Your code button opens the editor with the starter', async () => {
      await clickControl(page, 'Your code');
      const s = await until(page, (s) => s.on && s.code, 'Your code to open');
      return (s.code.includes('// DDA line drawing') && s.code.includes('plot(')) || s.code.slice(0, 200);
    });

    await check('typed in, the booklet\'s DDA runs in the worker and agrees', async () => {
      await typeCode(page, SOLUTION);
      const typed = await yours(page);
      if (typed.code.trim() !== SOLUTION.trim()) return `the editor holds: ${typed.code.slice(0, 300)}`;
      if ((await layout(page)).lecture) return 'typing L in the editor turned lecture mode on';
      const started = Date.now();
      await clickControl(page, '▶ Run');
      const s = await until(page, (s) => s.verdict && !s.running, 'the verdict');
      // A figure, not a test: the first run loads the script module too.
      console.log(`  (the first run, the script module loaded, and its verdict: ${Date.now() - started} ms)`);
      return (s.verdict.verdict === 'agrees' && s.side_by_side) || JSON.stringify(s.verdict);
    });
    ok('running fetched the script module', scriptRequests(requests).length >= 2, scriptRequests(requests).join(' '));
    await page.screenshot({ path: path.join(SHOTS, 'yours-typed-right.png') });

    await check('one line broken (< to <=) and x1 = 17: the first difference, both timelines there', async () => {
      // The cursor to the while line's `<`, and an `=` after it.
      const lines = SOLUTION.replace(/\n$/, '').split('\n');
      const row = lines.findIndex((l) => l.includes('while q[i] < end {'));
      await focusEditor(page);
      await page.keyboard.press('Control+End');
      // Up a row at a time (a long line wraps into rows) until the cursor is on that line: a
      // probe typed and taken back says where it is.
      for (let k = 0; k < 12; k++) {
        await page.keyboard.press('ArrowUp');
        await page.waitForTimeout(150);
        await page.keyboard.insertText('#');
        const probed = await codeUntil(page, (c) => c.includes('#'), 'the probe');
        const on = probed.split('\n').findIndex((l) => l.includes('#'));
        await page.keyboard.press('Backspace');
        await codeUntil(page, (c) => !c.includes('#'), 'the probe taken back');
        if (on === row) break;
      }
      await page.keyboard.press('End');
      for (let k = 0; k < ' end {'.length; k++) await page.keyboard.press('ArrowLeft');
      await page.waitForTimeout(300);
      await page.keyboard.insertText('=');
      await codeUntil(page, (c) => c !== lines.join('\n'), 'the = typed');
      const edited = await yours(page);
      if (edited.code.trim() !== BROKEN.trim()) {
        const got = edited.code.split('\n');
        const k = got.findIndex((l, i) => l !== lines[i]);
        return `the editor's line ${k + 1} is ${JSON.stringify(got[k])}, not ${JSON.stringify(lines[k])}`;
      }
      // x1 = 17 through the link, as a shared link would set it.
      await page.evaluate(() => {
        location.hash = location.hash.replace(/(^#|&)x1=[^&]*/, '$1x1=17');
      });
      await page.waitForFunction(() => location.hash.includes('x1=17'), null, { timeout: 5000 });
      await until(page, (s) => !s.running, 'the run on the new input');
      await clickControl(page, '▶ Run');
      const s = await until(page, (s) => s.verdict?.verdict === 'differs' && !s.running, 'the first difference');
      const v = s.verdict;
      const pixel = JSON.stringify(v.pixel) === '[17,9]';
      const said = v.sentence.includes('plotted (17, 9)');
      const there = s.student_step === v.student_step;
      return (pixel && said && there) || JSON.stringify({ v, student: s.student_step, lesson: s.lesson_step });
    });
    await page.screenshot({ path: path.join(SHOTS, 'yours-typed-wrong.png') });

    await check('a reload brings the code back from the link', async () => {
      await page.reload({ waitUntil: 'load' });
      await waitReady(page, problems);
      const s = await until(page, (s) => s.on && s.verdict, 'the run after the reload');
      return (s.code.trim() === BROKEN.trim() && s.verdict.verdict === 'differs') || JSON.stringify(s).slice(0, 300);
    });

    await check('a link without the code finds it in local storage', async () => {
      const fresh = await context.newPage();
      const more = watch(fresh, 'local storage');
      await fresh.goto(`${base}/#lesson=dda-line&yours=1`, { waitUntil: 'load' });
      await waitReady(fresh, more);
      const s = await until(fresh, (s) => s.on && s.code, 'Your code');
      checkProblems('local storage page', more);
      await fresh.close();
      return s.code.trim() === BROKEN.trim() || s.code.slice(0, 200);
    });

    await check('a script that never ends stops at its line, and the page steps meanwhile', async () => {
      await typeCode(page, 'let n = 0;\nwhile true {\n    n += 1;\n}');
      await clickControl(page, '▶ Run');
      const step = (await layout(page)).step;
      await page.keyboard.press('Escape');
      await page.mouse.click(200, 300);
      await page.keyboard.press('ArrowRight');
      await page.waitForTimeout(200);
      const moved = (await layout(page)).step !== step;
      const s = await until(page, (s) => s.verdict?.verdict === 'failed' && !s.running, 'the script to stop');
      const v = s.verdict;
      return (v.sentence.includes('stopped after') && (v.line === 2 || v.line === 3) && moved) || JSON.stringify({ v, moved });
    });
    await check('Stop ends a long run at once, and the next run gets a new worker', async () => {
      // Each call copies a 5,000-item array (the debugger copies arguments): seconds of work.
      await typeCode(page, 'fn f(a) { a.len() }\nlet a = [];\nfor i in 0..4999 { a.push(i); }\nfor k in 0..90000 { f(a); }');
      const before = (await yours(page)).verdict?.sentence;
      await clickControl(page, '▶ Run');
      await until(page, (s) => s.running, 'the run to start');
      await page.waitForTimeout(500);
      await clickControl(page, 'Stop');
      const stopped = await until(page, (s) => !s.running, 'the run to stop');
      // Stop gives no verdict: the one shown is still the last run's.
      if (stopped.verdict?.sentence !== before) return `after Stop: ${JSON.stringify(stopped.verdict)}`;
      await typeCode(page, SOLUTION);
      const started = Date.now();
      await clickControl(page, '▶ Run');
      const s = await until(page, (s) => s.verdict?.verdict === 'agrees' && !s.running, 'a run after the stop');
      console.log(`  (a run with the worker started again, and its verdict: ${Date.now() - started} ms)`);
      return s.side_by_side || 'not side by side';
    });
    checkProblems('your code', problems);
    await context.close();

    // -- the correct and the wrong DDA on a phone, a tablet, a projector and a desktop --
    const pack = async (page, code) =>
      page.evaluate(async (c) => {
        const stream = new Blob([c]).stream().pipeThrough(new CompressionStream('deflate-raw'));
        const bytes = new Uint8Array(await new Response(stream).arrayBuffer());
        let s = '';
        for (const b of bytes) s += String.fromCharCode(b);
        return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
      }, code);
    const sizes = [
      ['390x844', 390, 844, ''],
      ['768x1024', 768, 1024, ''],
      ['1024x768-lecture', 1024, 768, '&lecture=1'],
      ['1920x1080', 1920, 1080, ''],
    ];
    for (const [name, width, height, extra] of sizes) {
      const ctx = await browser.newContext({ viewport: { width, height } });
      const p = await ctx.newPage();
      const seen = watch(p, name);
      await p.goto(`${base}/#lesson=dda-line`, { waitUntil: 'load' });
      if (!(await check(`${name}: app starts`, () => waitReady(p, seen)))) continue;
      for (const [kind, code, verdict] of [['right', SOLUTION, 'agrees'], ['wrong', BROKEN, 'differs']]) {
        const packed = await pack(p, code);
        await p.evaluate((h) => {
          location.hash = h;
        }, `lesson=dda-line&x1=17&yours=1&code=${packed}${extra}`);
        await check(`${name}: the ${kind} DDA ${verdict}`, async () => {
          const s = await until(p, (s) => s.verdict?.verdict === verdict && !s.running && s.code.trim() === code.trim(), verdict);
          return s.side_by_side || 'not side by side';
        });
        // At the difference (or the end), as a student looks at it.
        if (kind === 'wrong') {
          await clickControl(p, 'Go to the difference').catch(() => {});
        }
        await p.waitForTimeout(400);
        await p.screenshot({ path: path.join(SHOTS, `yours-${name}-${kind}.png`) });
      }
      checkProblems(name, seen);
      await ctx.close();
    }
  } finally {
    await browser.close();
    server.close();
  }
  console.log(`your code: screenshots in ${SHOTS}, ${((Date.now() - t0) / 1000).toFixed(1)} s in the browser`);
}

await run('your code', main);
