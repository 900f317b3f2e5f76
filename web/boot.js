// Starts pixelstep (a file of its own, not an inline script, so that index.html's
// Content-Security-Policy can forbid inline scripts and eval).

const status = document.getElementById('pixelstep_status');
const canvas = document.getElementById('pixelstep_canvas');

// The buttons of the panic message (the app puts it over the canvas when it panics; the wasm
// has stopped by then, so the buttons are handled here).
document.addEventListener('click', (event) => {
  const action = event.target?.closest?.('#pixelstep_panic [data-action]')?.dataset.action;
  if (action === 'reload') location.reload();
  if (action === 'afresh') location.replace(location.pathname);
});

// What eframe 0.37's glow renderer asks for (WebGlContextOption::BestFirst): a "webgl2"
// context, else a "webgl" (WebGL 1) one, on the canvas it draws on. Asked here of a 1x1
// scratch canvas, left to the garbage collector (WEBGL_lose_context would make Firefox warn
// "WebGL context was lost"), so that the wasm is not even downloaded when neither exists.
function webglVersion() {
  for (const [kind, version] of [['webgl2', 2], ['webgl', 1]]) {
    try {
      const scratch = document.createElement('canvas');
      scratch.width = 1;
      scratch.height = 1;
      if (scratch.getContext(kind)) return version;
    } catch {
      // Some browsers throw rather than return null: treat it as "not available".
    }
  }
  return 0;
}

function el(tag, text, className) {
  const e = document.createElement(tag);
  if (text) e.textContent = text;
  if (className) e.className = className;
  return e;
}

// The status box, turned into a readable message (an alert for screen readers).
function showMessage(...children) {
  if (!status.isConnected) document.body.append(status);
  status.replaceChildren(...children);
  status.className = 'status message';
  status.setAttribute('role', 'alert');
}

// How to get WebGL, and what works without it.
function webglHelp() {
  const list = el('ul');
  const item = (...parts) => {
    const li = el('li');
    li.append(...parts);
    list.append(li);
  };
  item(
    'Turn on hardware acceleration in the browser’s settings, then restart the browser: ',
    el('b', 'Chrome or Edge'), ': Settings → System → “Use graphics acceleration when available”; ',
    el('b', 'Firefox'), ': Settings → General → Performance → “Use hardware acceleration when available”.',
  );
  item('In Firefox, ', el('code', 'about:config'), ' must have ', el('code', 'webgl.disabled'), ' set to false.');
  item('Update the graphics drivers (', el('code', 'chrome://gpu'), ' or Firefox’s ', el('code', 'about:support'),
    ' shows what the browser reports).');
  const cli = el('p');
  cli.append(
    'Without WebGL, pixelstep’s command line and native app still work: ',
    el('code', 'cargo run --release'), ' opens the app in a window, ',
    el('code', 'pixelstep trace'), ' and ', el('code', 'pixelstep render'),
    ' print and draw a lesson’s steps (see the README).',
  );
  return [list, cli];
}

function showNoWebGL() {
  const box = el('div', '', 'box');
  box.append(
    el('h1', 'pixelstep needs WebGL'),
    el('p', 'This browser could not create a WebGL context, and pixelstep draws with WebGL 2 ' +
      '(or WebGL 1). It is missing or turned off here. To turn it on:'),
    ...webglHelp(),
  );
  showMessage(box);
}

// A failed start: boot.js's own, or the one the app wrote into the status (main.rs).
function showFailure(text) {
  const box = el('div', '', 'box');
  box.append(el('h1', 'pixelstep failed to start'), el('pre', text.replace(/^\s*pixelstep failed to start:\s*/, '')));
  if (/webgl/i.test(text)) box.append(el('p', 'pixelstep draws with WebGL 2 (or WebGL 1). To turn it on:'), ...webglHelp());
  showMessage(box);
  status.classList.add('error');
}

// The app has started once eframe has sized the canvas's drawing buffer (from the default
// 300x150) for its first frame; until then the loading text stays, so that a failure the app
// reports into #pixelstep_status (main.rs, show_failure) during its asynchronous start is seen
// (removing it as soon as init() resolved lost that message). A canvas that really is 300x150
// (an embed in an iframe of the default size) counts as started after 120 frames; a failure
// after that still shows, in a new element that show_failure adds.
function whenDrawn() {
  return new Promise((resolve) => {
    let frames = 0;
    const poll = () => {
      if (status.classList.contains('error')) resolve(false);
      else if (!(canvas.width === 300 && canvas.height === 150) || ++frames > 120) requestAnimationFrame(() => resolve(true));
      else requestAnimationFrame(poll);
    };
    poll();
  });
}

// The wasm compiled as it downloads (served as application/wasm), or after it has, where the
// server sends another type.
async function compile(url) {
  const response = fetch(url);
  try {
    return await WebAssembly.compileStreaming(response);
  } catch (e) {
    const r = await response;
    if (!r.ok) throw new Error(`could not load ${url.pathname}: HTTP ${r.status}`);
    if (r.headers.get('content-type') === 'application/wasm') throw e;
    return WebAssembly.compile(await r.arrayBuffer());
  }
}

async function start() {
  if (webglVersion() === 0) {
    console.error('pixelstep cannot start: this browser has no WebGL (neither webgl2 nor webgl)');
    showNoWebGL();
    return;
  }
  // The start's phases, as performance marks (web/budgets.mjs reads them): the JavaScript
  // glue loaded, the wasm compiled while it streams in (its fetch is in the resource timing),
  // instantiated and started; the app marks its first update and boot.js the first frame.
  performance.mark('pixelstep:boot');
  const { default: init } = await import('./pixelstep.js');
  performance.mark('pixelstep:glue');
  const module = await compile(new URL('pixelstep_bg.wasm', import.meta.url));
  performance.mark('pixelstep:compiled');
  await init({ module_or_path: module });
  performance.mark('pixelstep:instantiated');
  if (await whenDrawn()) {
    performance.mark('pixelstep:first-frame');
    status.remove();
  } else {
    // The app wrote why it failed (class "status error"): keep it, as an alert.
    showFailure(status.textContent);
    return;
  }
  // Keep a copy for offline use (served from 127.0.0.1 or https only).
  if ('serviceWorker' in navigator) {
    navigator.serviceWorker.register('sw.js').catch((e) => console.warn('offline copy unavailable:', e));
  }
}

start().catch((e) => {
  console.error(e);
  showFailure('pixelstep failed to start: ' + (e && e.message ? e.message : String(e)));
});
