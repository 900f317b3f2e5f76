// pixelstep's service worker: after the first visit the app works with the network off.
// The build stamps VERSION with a hash of the bundle, so a new build replaces the old cache.
const VERSION = 'pixelstep-dev';
const FILES = ['./', 'index.html', 'boot.js', 'pixelstep.js', 'pixelstep_bg.wasm', 'style.css'];
// The script module (students' code) is not fetched with the rest, so that a first visit does
// not load it: it is kept when the page first asks for it (Your code opened), and from then on
// Your code works offline too.
const LATER = ['script-worker.js', 'pixelstep-script.js', 'pixelstep-script_bg.wasm'];

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(VERSION).then((cache) => cache.addAll(FILES)).then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((k) => k !== VERSION).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

// The app's own files only: from the cache first (they change only with a new build, which
// comes with a new VERSION), else from the network.
self.addEventListener('fetch', (event) => {
  const url = new URL(event.request.url);
  if (event.request.method !== 'GET' || url.origin !== self.location.origin) return;
  const later = LATER.some((f) => url.pathname.endsWith('/' + f));
  event.respondWith(
    caches.open(VERSION).then((cache) =>
      cache.match(event.request, { ignoreSearch: true }).then(
        (hit) =>
          hit ||
          fetch(event.request).then((response) => {
            if (later && response.ok) cache.put(event.request, response.clone());
            return response;
          }),
      ),
    ),
  );
});
