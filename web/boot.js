// Starts pixelstep (a file of its own, not an inline script, so that index.html's
// Content-Security-Policy can forbid inline scripts and eval).
import init from './pixelstep.js';

const status = document.getElementById('pixelstep_status');

// The buttons of the panic message (the app puts it over the canvas when it panics; the wasm
// has stopped by then, so the buttons are handled here).
document.addEventListener('click', (event) => {
  const action = event.target?.closest?.('#pixelstep_panic [data-action]')?.dataset.action;
  if (action === 'reload') location.reload();
  if (action === 'afresh') location.replace(location.pathname);
});

init()
  .then(() => {
    status.remove();
    // Keep a copy for offline use (served from 127.0.0.1 or https only).
    if ('serviceWorker' in navigator) {
      navigator.serviceWorker.register('sw.js').catch((e) => console.warn('offline copy unavailable:', e));
    }
  })
  .catch((e) => {
    console.error(e);
    status.classList.add('error');
    status.textContent = 'pixelstep failed to start: ' + (e && e.message ? e.message : String(e));
  });
