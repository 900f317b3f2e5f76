// The browser test's screen matrix (issue 16): the lessons at phone, tablet, desktop, 4K,
// projector (lecture mode) and embedded (iframe) sizes (every lesson at one size of each form,
// the rest in turn: see lessonsFor), read through the app's layout export,
// and real touch (CDP touch events: drag, tap, pinch, rotation) on a phone and a tablet.
//
//   web/build.sh && node web/e2e/screens.mjs
//
// Serves dist/ itself on 127.0.0.1 (a free port), plus a plain host page /__host.html holding
// the app in an <iframe>. One page per screen size; lessons are changed by setting
// location.hash (the app opens a changed hash), not by reloading. For each lesson it checks:
// the frame is drawn (pixelstep_layout() parses), the canvas area(s) lie inside the viewport and
// take at least a share of it (SHARE below), every handle is inside a canvas, no control is
// clipped by the viewport, on touch every enabled control is at least min_target on a side, and
// no console or page errors. A table of the measured shares and forms is printed at the end.
// Screenshots (dda-line, triangle-fill, raytrace at every size) go to
// target/e2e/screens-<size>-<lesson>.png.
// Env: PIXELSTEP_ROOT (project dir; default two levels up), PIXELSTEP_DIST (default $ROOT/dist),
// CHROMIUM (default /usr/bin/chromium); for debugging only: PIXELSTEP_SCREENS (size names,
// comma-separated, e.g. 390x844,embed-900x560) and PIXELSTEP_SCREENS_LESSONS (lesson ids).
// Last line: "screens: N passed, M failed"; exit code 1 when M > 0.

import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, MIME, ROOT, SHOTS, alarm, check, inputsChange, inputsOf, ok, run, serveDist, waitReady, LESSONS } from './harness.mjs';

const OPEN_TIMEOUT_MS = 30_000;
const KEY_TIMEOUT_MS = 10_000;
// The lessons photographed at every size.
const SHOT_LESSONS = ['dda-line', 'triangle-fill', 'raytrace'];

// The least share of the viewport the canvas area(s) must take, by kind of screen (the table
// printed at the end gives the measured minimum per size). In portrait the canvas is as high as
// its grid's shape needs at the full width and the tabs take the rest, so a wide grid (the
// perspective strip) has a small share there: the phone's and tablet's floors allow for it.
const SHARE = {
  phone: 0.15, // 390 x 844
  landscape: 0.35, // 844 x 390
  tablet: 0.25, // 768 x 1024, 1024 x 768
  wide: 0.4, // 1280 x 720, 1920 x 1080, a 4K screen
  lecture: 0.6, // 1024 x 768, 1280 x 720, 1920 x 1080 with lecture=on (issue 16)
  embed: 0.55, // a 900 x 560 iframe with embed=1
};

// The screen matrix. `form`: the layout each must take (null: printed, not asserted).
const SIZES = [
  { name: '390x844', w: 390, h: 844, dpr: 3, touch: true, mobile: true, kind: 'phone', form: 'phone', touchTests: true, rotate: true , every: true },
  { name: '844x390', w: 844, h: 390, dpr: 3, touch: true, mobile: true, kind: 'landscape', form: 'phone' },
  { name: '768x1024', w: 768, h: 1024, dpr: 2, touch: true, kind: 'tablet', form: 'narrow', touchTests: true , every: true },
  { name: '1024x768', w: 1024, h: 768, dpr: 2, touch: true, kind: 'tablet', form: 'narrow' },
  { name: '1024x768-lecture', w: 1024, h: 768, dpr: 1, lecture: true, kind: 'lecture', form: 'not wide' , every: true },
  { name: '1280x720', w: 1280, h: 720, dpr: 1, kind: 'wide', form: null },
  { name: '1280x720-lecture', w: 1280, h: 720, dpr: 1, lecture: true, kind: 'lecture', form: null },
  { name: '1920x1080', w: 1920, h: 1080, dpr: 1, kind: 'wide', form: 'wide' , every: true },
  { name: '1920x1080-lecture', w: 1920, h: 1080, dpr: 1, lecture: true, kind: 'lecture', form: null },
  // A 4K screen: 3840 x 2160 device pixels at a device pixel ratio of 2, as 4K monitors and
  // projectors run (1920 x 1080 CSS pixels, the drawing buffer 3840 x 2160).
  { name: '4k-3840x2160-dpr2', w: 1920, h: 1080, dpr: 2, kind: 'wide', form: 'wide' },
  { name: 'embed-900x560', w: 900, h: 560, dpr: 1, embed: true, kind: 'embed', form: null },
];
const FORMS = ['wide', 'narrow', 'phone'];

// Which lessons a size opens. Every lesson on one size of each form (`every`: the phone, the
// tablet, the desktop and the projector in lecture mode); on each other size the photographed
// lessons and, in turn, a third of the rest, so that every lesson is still seen at two or three
// of them. An explicit PIXELSTEP_SCREENS_LESSONS list is opened whole on every size.
function lessonsFor(size, lessons, explicit) {
  if (size.every || explicit) return lessons;
  const k = SIZES.filter((s) => !s.every).indexOf(size);
  return lessons.filter((id, i) => SHOT_LESSONS.includes(id) || i % 3 === k % 3);
}



// The page that embeds the app: plain (index.html's policy is its own), the iframe the size of
// the matrix's embed entry, no border.
const EMBED = SIZES.find((s) => s.embed);
const HOST_PAGE = `<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><link rel="icon" href="data:,"><title>pixelstep embedded</title>
<style>body { margin: 0; padding: 20px; background: #eee; font: 14px sans-serif; } iframe { border: 0; display: block; }</style></head>
<body><p>A page about rasterization, with pixelstep in it:</p>
<iframe id="app" width="${EMBED.w}" height="${EMBED.h}" title="pixelstep"></iframe>
<script src="__host.js"></script></body></html>
`;
// The iframe's address comes from the host page's own hash (#lesson=...&embed=1).
const HOST_SCRIPT = `document.getElementById('app').src = 'index.html' + location.hash;\n`;



// ---- page helpers -------------------------------------------------------------------------------
// `target` is a Page, or the iframe's Frame for the embedded size: both evaluate and wait alike.

// Watch a page (and its frames) for console errors and uncaught exceptions; warnings and failed
// requests are printed, not counted.
function watch(page, label) {
  const { fatal, fail } = alarm();
  const problems = { errors: [], fatal };
  page.on('console', (msg) => {
    const t = msg.type();
    if (t === 'error') {
      problems.errors.push(`console error: ${msg.text()}`);
      fail(`console error: ${msg.text()}`);
    }
    if (t === 'error' || (t === 'warning' && !/GPU stall due to ReadPixels/.test(msg.text()))) {
      console.log(`  [${label} console.${t}] ${msg.text()}`);
    }
  });
  page.on('pageerror', (err) => {
    problems.errors.push(`page error: ${err?.message ?? err}`);
    fail(`page error: ${err?.message ?? err}`);
    console.log(`  [${label} pageerror] ${err?.message ?? err}`);
  });
  page.on('requestfailed', (req) => console.log(`  [${label} requestfailed] ${req.url()} (${req.failure()?.errorText ?? 'failed'})`));
  page.on('response', (res) => {
    if (res.status() >= 400) console.log(`  [${label} http error] ${res.url()} (HTTP ${res.status()})`);
  });
  return problems;
}

const hashOf = (target) => target.evaluate(() => location.hash);
const hashParam = (target, key) => target.evaluate((k) => new URLSearchParams(location.hash.slice(1)).get(k), key);
const frames = (target, n = 2) =>
  target.evaluate(
    (k) =>
      new Promise((r) => {
        const next = (left) => (left === 0 ? r() : requestAnimationFrame(() => next(left - 1)));
        next(k);
      }),
    n,
  );

// What the app drew in its last frame: its layout (null when the build has no pixelstep_layout;
// an object with `unparsed` when it does not parse), its handles as [[x, y], …], the canvas
// element's box and whether the loading text is still there.
async function snapshot(target) {
  return target.evaluate(async () => {
    const m = await import('./pixelstep.js');
    const c = document.getElementById('pixelstep_canvas');
    const r = c.getBoundingClientRect();
    let layout = null;
    if (typeof m.pixelstep_layout === 'function') {
      const text = m.pixelstep_layout();
      try {
        layout = JSON.parse(text);
      } catch (e) {
        layout = { unparsed: String(text).slice(0, 200) };
      }
    }
    const flat = Array.from(m.pixelstep_handles());
    const handles = [];
    for (let i = 0; i + 1 < flat.length; i += 2) handles.push([flat[i], flat[i + 1]]);
    return {
      layout,
      handles,
      box: [r.left, r.top, r.width, r.height],
      buffer: [c.width, c.height, devicePixelRatio],
      status: document.getElementById('pixelstep_status') !== null,
      hash: location.hash,
    };
  });
}

// Waits until two snapshots a frame apart agree and the layout's step is the hash's
// (the frames after a change settle: the side panel may widen, egui sizes new areas).
async function settle(target, tries = 15) {
  // The frame that wrote the hash has been drawn: it is the first of the two.
  let prev = await snapshot(target);
  let cur = prev;
  for (let i = 0; i < tries; i++) {
    await frames(target, 1);
    cur = await snapshot(target);
    // The link counts from 1 (`at=`), the layout from 0.
    const at = new URLSearchParams(cur.hash.slice(1)).get('at');
    const hashStep = at === null ? null : String(Number(at) - 1);
    const agrees = !cur.layout || cur.layout.unparsed || String(cur.layout.step) === hashStep;
    if (prev && agrees && JSON.stringify(cur) === JSON.stringify(prev)) return cur;
    prev = cur;
  }
  return cur;
}

// Opens lesson `id` by changing the hash: waits until the app has taken it (its hash names the
// lesson and has a step).
async function openLesson(target, id, extra, problems) {
  await target.evaluate((h) => {
    location.hash = h;
  }, `#lesson=${id}${extra}`);
  await Promise.race([
    target.waitForFunction(
      (lesson) => {
        const q = new URLSearchParams(location.hash.slice(1));
        return q.get('lesson') === lesson && q.has('at');
      },
      id,
      { timeout: OPEN_TIMEOUT_MS, polling: 50 },
    ),
    problems.fatal,
  ]);
}

const r1 = (x) => (Number.isFinite(x) ? Math.round(x * 10) / 10 : x);
const rect = (r) => `[${r.map(r1).join(', ')}]`;
const inside = ([x, y], [cx, cy, cw, ch], tol = 1) => x >= cx - tol && x <= cx + cw + tol && y >= cy - tol && y <= cy + ch + tol;

// ---- real touch through the DevTools protocol ----------------------------------------------------
// Points are [x, y] in page CSS pixels; ids 0, 1 for the fingers.
function toucher(cdp) {
  const send = (type, points) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: points.map(([x, y], id) => ({ x, y, id, radiusX: 4, radiusY: 4, force: 1 })),
    });
  return {
    start: (points) => send('touchStart', points),
    move: (points) => send('touchMove', points),
    end: () => send('touchEnd', []),
  };
}

// ---- one lesson at one size ----------------------------------------------------------------------
function checkLesson(size, id, snap, stats) {
  const tag = `${size.name} ${id}`;
  const L = snap.layout;
  const drawn = ok(
    `${tag}: the frame is drawn (layout ${L && FORMS.includes(L.form) ? `form ${L.form}` : 'read'})`,
    !snap.status && L !== null && !L.unparsed && FORMS.includes(L.form) && Array.isArray(L.viewport) && Array.isArray(L.canvases),
    snap.status
      ? 'the loading text #pixelstep_status is still there'
      : L === null
        ? 'this build exports no pixelstep_layout'
        : L.unparsed
          ? `pixelstep_layout() does not parse: ${L.unparsed}`
          : `form ${JSON.stringify(L.form)}, viewport ${JSON.stringify(L.viewport)}, canvases ${JSON.stringify(L.canvases)}`,
  );
  if (!drawn) return;
  const [vw, vh] = L.viewport;
  stats.forms.add(L.form);
  // The viewport the app reports is its canvas element's box (the element fills the page).
  const [, , bw, bh] = snap.box;
  // ... and its drawing buffer has the screen's device pixels.
  const [cw, ch, dpr] = snap.buffer;
  ok(
    `${tag}: the viewport ${r1(vw)} x ${r1(vh)} is the canvas element's box, its buffer ${cw} x ${ch} at DPR ${dpr}`,
    Math.abs(vw - bw) <= 1 && Math.abs(vh - bh) <= 1 && Math.abs(cw - bw * dpr) <= dpr && Math.abs(ch - bh * dpr) <= dpr,
    `element ${r1(bw)} x ${r1(bh)} CSS px`,
  );
  // What the app knows of the screen: touch (then 44 px targets), lecture mode, embedded.
  const want = { touch: !!size.touch, lecture: !!size.lecture, embed: !!size.embed, min_target: size.touch ? 44 : 0 };
  const got = { touch: L.touch, lecture: L.lecture, embed: L.embed, min_target: L.min_target };
  ok(
    `${tag}: the layout says touch ${want.touch}, lecture ${want.lecture}, embed ${want.embed}, min_target ${want.min_target}`,
    Object.keys(want).every((k) => got[k] === want[k]),
    JSON.stringify(got),
  );
  // The form: under 600 CSS px wide a phone; the projector never wide; large screens wide.
  const wantForm = size.w < 600 ? 'phone' : size.form;
  if (wantForm) {
    const good = wantForm === 'not wide' ? L.form !== 'wide' : L.form === wantForm;
    ok(`${tag}: the form is ${wantForm}`, good, `form ${L.form} at ${vw} x ${vh}`);
  }
  // The canvas area(s): inside the viewport, and a share of it.
  const canvases = L.canvases;
  const outside = canvases.filter(([x, y, w, h]) => !(x >= -1 && y >= -1 && x + w <= vw + 1 && y + h <= vh + 1 && w > 0 && h > 0));
  const share = canvases.reduce((s, [, , w, h]) => s + Math.max(0, w) * Math.max(0, h), 0) / (vw * vh);
  const least = SHARE[size.kind];
  if (!(stats.minShare <= share)) {
    stats.minShare = share;
    stats.minLesson = id;
  }
  stats.maxShare = Math.max(stats.maxShare ?? 0, share);
  ok(
    `${tag}: ${canvases.length} canvas area(s) inside the viewport, share ${share.toFixed(3)} >= ${least}`,
    canvases.length >= 1 && canvases.length <= 2 && outside.length === 0 && share >= least,
    `${canvases.length} area(s) ${canvases.map(rect).join(' ')}${outside.length ? `, outside ${vw} x ${vh}: ${outside.map(rect).join(' ')}` : ''}, share ${share.toFixed(3)} (least ${least})`,
  );
  // Every handle inside a canvas area.
  const lost = snap.handles.filter((p) => !canvases.some((c) => inside(p, c)));
  ok(
    `${tag}: ${snap.handles.length} handle(s) inside a canvas area`,
    lost.length === 0,
    `outside ${canvases.map(rect).join(' ')}: ${lost.map(rect).join(' ')}`,
  );
  // The controls: none clipped by the viewport; on touch, every enabled one finger-sized.
  const controls = L.controls ?? [];
  const clipped = controls.filter(({ rect: [x, y, w, h] }) => !(x >= -1 && y >= -1 && x + w <= vw + 1 && y + h <= vh + 1));
  ok(
    `${tag}: ${controls.length} control(s) inside the viewport`,
    Array.isArray(L.controls) && clipped.length === 0,
    Array.isArray(L.controls) ? `clipped by ${vw} x ${vh}: ${clipped.map((c) => `"${c.name}" ${rect(c.rect)}`).join(', ')}` : 'no controls list',
  );
  if (size.touch) {
    const m = L.min_target;
    const small = controls.filter(({ enabled, rect: [, , w, h] }) => enabled && (w < m - 0.5 || h < m - 0.5));
    ok(
      `${tag}: every enabled control at least ${m} x ${m}`,
      small.length === 0,
      `${small.length} smaller: ${small.map((c) => `"${c.name}" ${r1(c.rect[2])} x ${r1(c.rect[3])}`).join(', ')}`,
    );
  }
}

// ---- the touch gestures on dda-line (phone and tablet) -------------------------------------------
async function touchTests(page, context, size, problems, formsBySize) {
  const tag = `${size.name} touch`;
  const cdp = await context.newCDPSession(page);
  const t = toucher(cdp);
  const tick = () => frames(page, 1);
  const controlNamed = (snap, prefix) => (snap.layout?.controls ?? []).find((c) => c.name.startsWith(prefix));
  // Page coordinates of a point the app gives relative to its canvas element.
  const onPage = (snap, [x, y]) => [snap.box[0] + x, snap.box[1] + y];
  const tap = async (snap, prefix) => {
    const c = controlNamed(snap, prefix);
    if (!c) throw new Error(`no control named "${prefix}…" in the layout (${(snap.layout?.controls ?? []).map((k) => k.name).join(', ') || (snap.layout ? 'none' : 'no pixelstep_layout')})`);
    if (!c.enabled) throw new Error(`"${c.name}" is disabled`);
    const [x, y, w, h] = c.rect;
    const p = onPage(snap, [x + w / 2, y + h / 2]);
    // Down and up sent back to back (one egui frame, as e2e.mjs's mouse clicks): with frames of
    // a second or more on a loaded machine, a finger held across frames can outlast egui's
    // longest click (0.8 s) and count as a press, not a tap.
    await Promise.all([t.start([p]), t.end()]);
    return c;
  };

  // (A hash naming the lesson already open, with nothing else, is not written back with its
  // step by the app: open dda-line only when another lesson is open.)
  if ((await hashParam(page, 'lesson')) !== 'dda-line') await openLesson(page, 'dda-line', '', problems);
  let snap = await settle(page);

  await check(`${tag}: a one-finger drag of dda-line's handle 0 by 40 px changes the inputs in the link`, async () => {
    if (snap.handles.length === 0) return 'no handle drawn';
    const before = await inputsOf(page);
    const [hx, hy] = snap.handles[0];
    // Toward the middle of the (first) canvas area, or of the viewport when there is no layout.
    const c = snap.layout?.canvases?.[0] ?? [0, 0, snap.box[2], snap.box[3]];
    const [mx, my] = [c[0] + c[2] / 2, c[1] + c[3] / 2];
    const len = Math.hypot(mx - hx, my - hy) || 1;
    const [ux, uy] = [(mx - hx) / len, (my - hy) / len];
    const moves = 8;
    const p0 = onPage(snap, [hx, hy]);
    await t.start([p0]);
    await tick();
    for (let k = 1; k <= moves; k++) {
      await t.move([[p0[0] + (40 * k * ux) / moves, p0[1] + (40 * k * uy) / moves]]);
      await tick();
    }
    await t.end();
    try {
      await inputsChange(page, before, KEY_TIMEOUT_MS);
    } catch {
      return `the inputs stayed ${before} (handle 0 at ${rect([hx, hy])}, dragged toward ${rect([mx, my])})`;
    }
    console.log(`  screens: ${tag}: inputs ${before} -> ${await inputsOf(page)}`);
    return true;
  });
  snap = await settle(page);

  await check(`${tag}: a tap on Next advances the step by exactly 1`, async () => {
    const before = snap.layout?.step;
    const hashBefore = Number(await hashParam(page, 'at'));
    const c = await tap(snap, 'Next');
    await page.waitForFunction((b) => Number(new URLSearchParams(location.hash.slice(1)).get('at')) !== b, hashBefore, { timeout: KEY_TIMEOUT_MS });
    await page.waitForTimeout(300);
    snap = await settle(page);
    const hashAfter = Number(await hashParam(page, 'at'));
    const after = snap.layout?.step;
    return (after === before + 1 && hashAfter === hashBefore + 1) || `"${c.name}": layout step ${before} -> ${after}, hash step ${hashBefore} -> ${hashAfter}`;
  });
  // One more, for the rotation to keep a step other than the first.
  await check(`${tag}: a second tap on Next advances it again`, async () => {
    const before = snap.layout?.step;
    await tap(snap, 'Next');
    await page.waitForFunction((b) => Number(new URLSearchParams(location.hash.slice(1)).get('at')) === b + 2, before, { timeout: KEY_TIMEOUT_MS });
    snap = await settle(page);
    return snap.layout?.step === before + 1 || `layout step ${before} -> ${snap.layout?.step}`;
  });

  await check(`${tag}: two fingers moving apart (60 -> 200 px) in the canvas zoom in`, async () => {
    const z0 = snap.layout?.zoom;
    const c = snap.layout?.canvases?.[0];
    if (!c) return 'no canvas area in the layout';
    const [cx, cy] = onPage(snap, [c[0] + c[2] / 2, c[1] + c[3] / 2]);
    const fingers = (d) => [[cx - d / 2, cy], [cx + d / 2, cy]];
    await t.start([fingers(60)[0]]);
    await tick();
    await t.start(fingers(60));
    await tick();
    for (let k = 1; k <= 10; k++) {
      await t.move(fingers(60 + 14 * k));
      await tick();
    }
    await t.end();
    snap = await settle(page);
    const z = snap.layout?.zoom;
    console.log(`  screens: ${tag}: pinch zoom ${z0} -> ${z}, hash ${snap.hash}`);
    return (z0 === 1 && z > 1) || `zoom ${z0} -> ${z}`;
  });

  if (!(snap.layout?.zoom > 1)) {
    // So that the rotation and Fit are still tried zoomed in: the + button, tapped twice.
    await check(`${tag}: (the pinch did not zoom) two taps on + zoom in`, async () => {
      for (let k = 0; k < 2; k++) {
        const z = snap.layout?.zoom;
        await tap(snap, '+');
        await page.waitForTimeout(200);
        snap = await settle(page);
        if (!(snap.layout?.zoom > z)) return `zoom ${z} -> ${snap.layout?.zoom} after tap ${k + 1}`;
      }
      return true;
    });
  }

  if (size.rotate) {
    // Turned sideways and back: the re-layout keeps the step, the inputs and the zoom.
    const state = async () => ({ step: snap.layout?.step, hashStep: await hashParam(page, 'at'), inputs: await inputsOf(page), zoom: snap.layout?.zoom });
    const before = await state();
    for (const [w, h, name] of [[size.h, size.w, 'sideways'], [size.w, size.h, 'upright again']]) {
      await check(`${tag}: turned ${name} (${w} x ${h}) it keeps the step, the inputs and the zoom; the form follows`, async () => {
        await page.setViewportSize({ width: w, height: h });
        await page.waitForFunction(([ww, hh]) => innerWidth === ww && innerHeight === hh, [w, h], { timeout: KEY_TIMEOUT_MS });
        await page.waitForTimeout(200);
        snap = await settle(page);
        const now = await state();
        const vp = snap.layout?.viewport ?? [];
        const wantForm = formsBySize[`${w}x${h}`] ?? (w < 600 || h < 480 ? 'phone' : null);
        const same = now.step === before.step && now.hashStep === before.hashStep && now.inputs === before.inputs && Math.abs(now.zoom - before.zoom) < 1e-6;
        const followed = Math.abs(vp[0] - w) <= 1 && Math.abs(vp[1] - h) <= 1 && (!wantForm || snap.layout?.form === wantForm);
        return (same && followed) ||
          `before ${JSON.stringify(before)}, after ${JSON.stringify(now)}; viewport ${JSON.stringify(vp)}, form ${snap.layout?.form} (want ${wantForm})`;
      });
    }
  }

  await check(`${tag}: a tap on Fit shows the whole grid again (zoom 1)`, async () => {
    const z0 = snap.layout?.zoom;
    const c = await tap(snap, 'Fit');
    await page.waitForTimeout(200);
    snap = await settle(page);
    const z = snap.layout?.zoom;
    return z === 1 || `"${c.name}": zoom ${z0} -> ${z}`;
  });
  await cdp.detach();
}

// ---- one screen size -----------------------------------------------------------------------------
async function runSize(browser, base, size, lessons, formsBySize) {
  const t0 = Date.now();
  const stats = { name: size.name, forms: new Set(), minShare: undefined, minLesson: null, maxShare: undefined, seconds: 0, openMs: 0, settleMs: 0, shotMs: 0 };
  const extra = `${size.lecture ? '&lecture=on' : ''}${size.embed ? '&embed=1' : ''}`;
  const context = await browser.newContext({
    viewport: size.embed ? { width: size.w + 200, height: size.h + 200 } : { width: size.w, height: size.h },
    deviceScaleFactor: size.dpr,
    hasTouch: !!size.touch,
    isMobile: !!size.mobile,
  });
  const page = await context.newPage();
  const problems = watch(page, size.name);
  try {
    let target = page;
    let frameBox = null;
    const first = `#lesson=${lessons[0]}${extra}`;
    const ready = await check(`${size.name}: app starts${size.embed ? ' in an iframe' : ''} (${size.w} x ${size.h}, DPR ${size.dpr}${size.touch ? ', touch' : ''}${size.lecture ? ', lecture=on' : ''})`, async () => {
      if (size.embed) {
        await page.goto(`${base}/__host.html${first}`, { waitUntil: 'load' });
        const el = await page.waitForSelector('#app');
        target = await el.contentFrame();
        await target.waitForLoadState('load');
        frameBox = el;
      } else {
        await page.goto(`${base}/${first}`, { waitUntil: 'load' });
      }
      await waitReady(target, problems);
    });
    if (!ready) return stats;
    if (size.embed) {
      await check(`${size.name}: the frame runs the app (its exports answer, its box is ${size.w} x ${size.h})`, async () => {
        const [box, handles] = await Promise.all([
          frameBox.boundingBox(),
          target.evaluate(async () => (await import('./pixelstep.js')).pixelstep_handles().length),
        ]);
        return (Math.abs(box.width - size.w) <= 1 && Math.abs(box.height - size.h) <= 1 && Number.isFinite(handles)) || `box ${JSON.stringify(box)}, handles ${handles}`;
      });
    }
    for (const [i, id] of lessons.entries()) {
      const errorsBefore = problems.errors.length;
      let t = Date.now();
      const opened = i === 0 || (await check(`${size.name} ${id}: opens from a changed hash`, () => openLesson(target, id, extra, problems)));
      stats.openMs += Date.now() - t;
      if (opened) {
        t = Date.now();
        const snap = await settle(target);
        stats.settleMs += Date.now() - t;
        checkLesson(size, id, snap, stats);
        if (i === 0 && size.lecture) {
          const h = snap.hash;
          ok(`${size.name}: the link keeps lecture mode`, /[#&]lecture=(1|on)(&|$)/.test(h), h);
        }
        if (SHOT_LESSONS.includes(id)) {
          t = Date.now();
          const file = path.join(SHOTS, `screens-${size.name}-${id}.png`);
          // The 4K screen at CSS scale (7680 x 4320 device pixels would be slow and large).
          if (size.embed) await frameBox.screenshot({ path: file });
          else await page.screenshot({ path: file, scale: size.dpr > 1 && size.w > 2000 ? 'css' : 'device' });
          stats.shotMs += Date.now() - t;
        }
      }
      const fresh = problems.errors.slice(errorsBefore);
      ok(`${size.name} ${id}: no console or page errors`, fresh.length === 0, fresh.join(' | '));
    }
    if (size.touchTests && lessons.includes('dda-line')) {
      const errorsBefore = problems.errors.length;
      await touchTests(page, context, size, problems, formsBySize);
      const fresh = problems.errors.slice(errorsBefore);
      ok(`${size.name} touch: no console or page errors`, fresh.length === 0, fresh.join(' | '));
    }
  } finally {
    stats.seconds = (Date.now() - t0) / 1000;
    const sec = (ms) => (ms / 1000).toFixed(1);
    console.log(`  screens: ${size.name}: ${stats.seconds.toFixed(1)} s (opening lessons ${sec(stats.openMs)} s, settling ${sec(stats.settleMs)} s, screenshots ${sec(stats.shotMs)} s)`);
    await context.close();
  }
  return stats;
}

// ---- the test -----------------------------------------------------------------------------------
async function main() {
  const served = await serveDist('screens', {
    '/__host.html': [MIME['.html'], HOST_PAGE],
    '/__host.js': [MIME['.js'], HOST_SCRIPT],
  });
  if (!served) return;
  const { server, base } = served;
  const pick = (env, all, key) => (process.env[env] ? all.filter((x) => process.env[env].split(',').includes(key(x))) : all);
  const sizes = pick('PIXELSTEP_SCREENS', SIZES, (s) => s.name);
  const lessons = pick('PIXELSTEP_SCREENS_LESSONS', LESSONS, (l) => l);
  if (sizes.length < SIZES.length || lessons.length < LESSONS.length) {
    console.log(`screens: only ${sizes.map((s) => s.name).join(', ')}; lessons ${lessons.join(', ')}`);
  }
  const t0 = Date.now();
  // One browser per device pixel ratio, started with --force-device-scale-factor: with the
  // context's deviceScaleFactor alone, headless Chromium emulates window.devicePixelRatio but its
  // ResizeObserver's devicePixelContentBoxSize stays in CSS pixels, so eframe (which sizes the
  // drawing buffer from it and divides by devicePixelRatio) would lay out a screen DPR times
  // smaller than the page, drawn DPR times too large.
  const browsers = new Map();
  const browserFor = async (dpr) => {
    if (!browsers.has(dpr)) {
      const b = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS, `--force-device-scale-factor=${dpr}`] });
      if (browsers.size === 0) console.log(`screens: ${CHROMIUM} ${b.version()}`);
      browsers.set(dpr, b);
    }
    return browsers.get(dpr);
  };
  const table = [];
  // The form each size took on dda-line, for the rotation check (the landscape phone before the
  // phone: the matrix order puts 844x390 after 390x844, so the rotation runs last).
  const formsBySize = {};
  try {
    const order = [...sizes.filter((s) => !s.touchTests), ...sizes.filter((s) => s.touchTests)];
    for (const size of order) {
      console.log(`screens: ${size.name}`);
      const mine = lessonsFor(size, lessons, Boolean(process.env.PIXELSTEP_SCREENS_LESSONS));
      const stats = await runSize(await browserFor(size.dpr), base, size, mine, formsBySize);
      if (stats.forms.size === 1) formsBySize[`${size.w}x${size.h}`] ??= [...stats.forms][0];
      table.push([size, stats]);
    }
  } finally {
    for (const b of browsers.values()) await b.close();
    server.close();
  }
  console.log('screens: the canvas share of the viewport (least over the lessons) and the form, per size');
  console.log(`  ${'size'.padEnd(19)} ${'form'.padEnd(13)} ${'least share'.padEnd(12)} ${'(lesson)'.padEnd(21)} ${'most'.padEnd(6)} ${'needed'.padEnd(7)} seconds`);
  for (const [size, s] of table.sort((a, b) => SIZES.indexOf(a[0]) - SIZES.indexOf(b[0]))) {
    const least = s.minShare === undefined ? '-' : s.minShare.toFixed(3);
    const most = s.maxShare === undefined ? '-' : s.maxShare.toFixed(3);
    console.log(`  ${size.name.padEnd(19)} ${([...s.forms].join('/') || '-').padEnd(13)} ${least.padEnd(12)} ${(s.minLesson ?? '-').padEnd(21)} ${most.padEnd(6)} ${String(SHARE[size.kind]).padEnd(7)} ${s.seconds.toFixed(1)}`);
  }
  console.log(`screens: screenshots in ${SHOTS}, ${((Date.now() - t0) / 1000).toFixed(1)} s in the browser`);
}

await run('screens', main);
