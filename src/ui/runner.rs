//! Runs a student's script off the UI thread, so that nothing a script does freezes the app:
//! natively on a thread of its own, on the web in the script worker (`web/script-worker.js`,
//! which loads the script module the first time it is asked). One run at a time; a run that
//! outlives [`TIMEOUT`] is stopped (the web worker is ended and a new one made for the next).

use crate::student::{Input, Run};

/// How long a run may take before the app stops it, in seconds: past the script's own clock
/// limit (10 s, which ends a run with its partial trace), so that this only catches a run
/// stuck inside one operation.
pub const TIMEOUT: f64 = 15.0;

use super::clock::seconds;

/// What came back.
#[derive(Debug)]
pub enum Reply {
    /// The run.
    Run(Box<Run>),
    /// The engine could not run it (it failed to load, it was stopped): why, in a sentence.
    Failed(String),
}

/// The runner: at most one run in flight.
#[derive(Default)]
pub struct ScriptRunner {
    /// The number of the last run asked for.
    asked: u64,
    /// When the run in flight started (see [`seconds`]), if one is.
    started: Option<f64>,
    /// Why the run asked last could not start, for the next poll.
    failed: Option<String>,
    #[cfg(target_arch = "wasm32")]
    worker: Option<web::Worker>,
    #[cfg(all(not(target_arch = "wasm32"), feature = "script"))]
    inbox: Option<std::sync::mpsc::Receiver<Run>>,
}

impl ScriptRunner {
    /// Whether a run is in flight.
    pub fn busy(&self) -> bool {
        self.started.is_some()
    }

    /// Starts running `code` on `inputs` and a `screen` (width, height); a run in flight is
    /// stopped first. `ctx` is asked to repaint when the run comes back.
    pub fn start(
        &mut self,
        ctx: &egui::Context,
        code: &str,
        inputs: &[(String, Input)],
        screen: (i64, i64),
    ) {
        self.stop();
        self.asked += 1;
        self.started = Some(seconds());
        #[cfg(target_arch = "wasm32")]
        {
            let worker = match self.worker.take() {
                Some(w) => Ok(w),
                None => web::Worker::start(ctx),
            };
            match worker {
                Ok(w) => {
                    w.post(self.asked, code, inputs, screen);
                    self.worker = Some(w);
                }
                Err(e) => self.fail_soon(e),
            }
        }
        #[cfg(all(not(target_arch = "wasm32"), feature = "script"))]
        {
            let (send, receive) = std::sync::mpsc::channel();
            let (code, inputs, ctx) = (code.to_owned(), inputs.to_vec(), ctx.clone());
            let spawned = std::thread::Builder::new()
                .name("pixelstep script".to_owned())
                .spawn(move || {
                    let limits = crate::script::Limits::default();
                    let _ = send.send(crate::script::run(&code, &inputs, screen, &limits));
                    ctx.request_repaint();
                });
            match spawned {
                Ok(_) => self.inbox = Some(receive),
                Err(e) => self.fail_soon(format!("could not start a thread for the script: {e}")),
            }
        }
        #[cfg(all(not(target_arch = "wasm32"), not(feature = "script")))]
        {
            let _ = (code, inputs, screen);
            self.fail_soon(
                "this build of pixelstep has no script engine (build it with the `script` \
                 feature, as the default build does)"
                    .to_owned(),
            );
        }
    }

    /// The reply to the run in flight, once it has come (or the run has been stopped for
    /// taking too long).
    pub fn poll(&mut self) -> Option<Reply> {
        let started = self.started?;
        let now = seconds();
        let reply = self.take_reply();
        if reply.is_some() {
            self.started = None;
            return reply;
        }
        if now - started > TIMEOUT {
            self.stop();
            return Some(Reply::Failed(format!(
                "stopped: the script ran for more than {TIMEOUT} s without coming back"
            )));
        }
        None
    }

    /// Stops the run in flight, if any (its reply, should it come, is dropped).
    pub fn stop(&mut self) {
        if self.started.take().is_none() {
            return;
        }
        #[cfg(target_arch = "wasm32")]
        if let Some(w) = self.worker.take() {
            w.end();
        }
        // A native run cannot be ended from outside, but it stops by itself within the limits'
        // ten seconds; its reply goes nowhere.
        #[cfg(all(not(target_arch = "wasm32"), feature = "script"))]
        {
            self.inbox = None;
        }
    }

    /// The reply that came back for the run asked last, if it has.
    fn take_reply(&mut self) -> Option<Reply> {
        if let Some(why) = self.failed.take() {
            return Some(Reply::Failed(why));
        }
        #[cfg(target_arch = "wasm32")]
        {
            let reply = self.worker.as_ref()?.take(self.asked)?;
            // A worker whose engine failed may be broken: the next run gets a new one.
            if matches!(reply, Reply::Failed(_)) {
                if let Some(w) = self.worker.take() {
                    w.end();
                }
            }
            Some(reply)
        }
        #[cfg(all(not(target_arch = "wasm32"), feature = "script"))]
        {
            let inbox = self.inbox.as_ref()?;
            match inbox.try_recv() {
                Ok(run) => {
                    self.inbox = None;
                    Some(Reply::Run(Box::new(run)))
                }
                Err(std::sync::mpsc::TryRecvError::Empty) => None,
                Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                    self.inbox = None;
                    Some(Reply::Failed(
                        "the script's thread ended without a result (the engine failed)".to_owned(),
                    ))
                }
            }
        }
        #[cfg(all(not(target_arch = "wasm32"), not(feature = "script")))]
        None
    }

    /// Reports `why` as the reply to the run just asked for, at the next poll.
    fn fail_soon(&mut self, why: String) {
        self.failed = Some(why);
    }
}

/// The script worker, from the page's side.
#[cfg(target_arch = "wasm32")]
mod web {
    use super::Reply;
    use crate::student::{run::inputs_json, Input, Run};
    use std::cell::{Cell, RefCell};
    use std::rc::Rc;
    use wasm_bindgen::closure::Closure;
    use wasm_bindgen::{JsCast as _, JsValue};

    /// Replies that came back, by run number.
    type Inbox = Rc<RefCell<Vec<(u64, Reply)>>>;

    /// A running script worker and what it sent back.
    pub struct Worker {
        worker: Option<web_sys::Worker>,
        inbox: Inbox,
        /// The run asked last: an error event carries no run number.
        last: Rc<Cell<u64>>,
        _on_message: Option<Closure<dyn FnMut(web_sys::MessageEvent)>>,
        _on_error: Option<Closure<dyn FnMut(web_sys::Event)>>,
    }

    impl Worker {
        /// Starts the worker (it loads the script module); `ctx` repaints on each reply.
        pub fn start(ctx: &egui::Context) -> Result<Self, String> {
            let options = web_sys::WorkerOptions::new();
            options.set_type(web_sys::WorkerType::Module);
            let worker = web_sys::Worker::new_with_options("./script-worker.js", &options)
                .map_err(|e| format!("could not start the script worker: {}", words(&e)))?;
            let inbox: Inbox = Rc::default();
            let last = Rc::new(Cell::new(0));
            let (into, repaint) = (inbox.clone(), ctx.clone());
            let on_message = Closure::<dyn FnMut(_)>::new(move |e: web_sys::MessageEvent| {
                let data = e.data();
                let get = |k: &str| js_sys::Reflect::get(&data, &JsValue::from_str(k)).ok();
                let id = get("id").and_then(|v| v.as_f64()).unwrap_or(0.0) as u64;
                let run = get("run").and_then(|v| v.as_string());
                let failed = get("failed").and_then(|v| v.as_string());
                let reply = match (run, failed) {
                    (Some(run), _) => match serde_json::from_str(&run)
                        .ok()
                        .and_then(|j| Run::from_json(&j))
                    {
                        Some(run) => Reply::Run(Box::new(run)),
                        None => Reply::Failed(
                            "the script module sent back a run the app cannot read".to_owned(),
                        ),
                    },
                    (None, Some(why)) => Reply::Failed(format!("the script engine failed: {why}")),
                    (None, None) => {
                        Reply::Failed("the script worker sent back an empty reply".to_owned())
                    }
                };
                into.borrow_mut().push((id, reply));
                repaint.request_repaint();
            });
            let (into, repaint, asked) = (inbox.clone(), ctx.clone(), last.clone());
            let on_error = Closure::<dyn FnMut(_)>::new(move |e: web_sys::Event| {
                let message = e
                    .dyn_ref::<web_sys::ErrorEvent>()
                    .map(web_sys::ErrorEvent::message)
                    .filter(|m| !m.is_empty())
                    .unwrap_or_else(|| "its module could not be loaded".to_owned());
                let why = format!("the script worker failed: {message}");
                into.borrow_mut().push((asked.get(), Reply::Failed(why)));
                repaint.request_repaint();
            });
            worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
            worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
            Ok(Self {
                worker: Some(worker),
                inbox,
                last,
                _on_message: Some(on_message),
                _on_error: Some(on_error),
            })
        }

        /// Asks for run number `id`.
        pub fn post(&self, id: u64, code: &str, inputs: &[(String, Input)], screen: (i64, i64)) {
            self.last.set(id);
            let Some(worker) = &self.worker else {
                return;
            };
            let message = js_sys::Object::new();
            let size = |v: i64| f64::from(v.clamp(0, i64::from(i32::MAX)) as i32);
            let fields: [(&str, JsValue); 5] = [
                ("id", JsValue::from_f64(id as f64)),
                ("code", JsValue::from_str(code)),
                (
                    "inputs",
                    JsValue::from_str(&inputs_json(inputs).to_string()),
                ),
                ("width", JsValue::from_f64(size(screen.0))),
                ("height", JsValue::from_f64(size(screen.1))),
            ];
            for (name, value) in fields {
                let _ = js_sys::Reflect::set(&message, &JsValue::from_str(name), &value);
            }
            if let Err(e) = worker.post_message(&message) {
                let why = format!("could not send the script to its worker: {}", words(&e));
                self.inbox.borrow_mut().push((id, Reply::Failed(why)));
            }
        }

        /// The reply to run `id`, if it has come (replies to earlier runs are dropped).
        pub fn take(&self, id: u64) -> Option<Reply> {
            let mut inbox = self.inbox.borrow_mut();
            inbox.retain(|(k, _)| *k >= id);
            let at = inbox.iter().position(|(k, _)| *k == id)?;
            Some(inbox.remove(at).1)
        }

        /// Ends the worker, whatever it is doing.
        pub fn end(mut self) {
            if let Some(worker) = self.worker.take() {
                worker.set_onmessage(None);
                worker.set_onerror(None);
                worker.terminate();
            }
        }
    }

    /// A JavaScript error in words.
    fn words(e: &JsValue) -> String {
        e.dyn_ref::<js_sys::Error>()
            .map(|e| String::from(e.message()))
            .or_else(|| e.as_string())
            .unwrap_or_else(|| format!("{e:?}"))
    }
}
