// pixelstep's script worker: runs a student's script off the page's thread, so that nothing a
// script does can freeze the page (the app stops a run that takes too long by ending this
// worker). It loads the script module (pixelstep-script.js and its wasm) when the app first
// runs a script, that is when a student opens "Your code".
//
// In:  { id, code, inputs, width, height }   (inputs: JSON text, name -> input)
// Out: { id, run }                           (run: the run's JSON text)
//   or { id, failed }                        (the engine itself failed: a sentence)
import init, { run_script } from './pixelstep-script.js';

const ready = init();

self.onmessage = async (event) => {
  const { id, code, inputs, width, height } = event.data;
  try {
    await ready;
    self.postMessage({ id, run: run_script(code, inputs, width, height) });
  } catch (e) {
    self.postMessage({ id, failed: String((e && e.message) || e) });
  }
};
