//! Students' code kept across a reload or a crash: in the browser's local storage on the web
//! (`pixelstep.code.<lesson>`), natively in a file per lesson in a folder the window is given
//! (`<config>/pixelstep/code/<lesson>.rhai`; none in tests, which keep nothing).

/// Where code is kept.
#[derive(Clone, Debug, Default)]
pub struct Kept {
    /// Natively, the folder of the lessons' files; `None` keeps nothing.
    #[cfg(not(target_arch = "wasm32"))]
    pub folder: Option<std::path::PathBuf>,
}

impl Kept {
    /// The folder a native window keeps code in: `$XDG_CONFIG_HOME/pixelstep/code`, else
    /// `~/.config/pixelstep/code` (`%APPDATA%\pixelstep\code` on Windows).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn native() -> Self {
        let env = |k: &str| std::env::var_os(k).filter(|v| !v.is_empty());
        let base = env("XDG_CONFIG_HOME")
            .map(std::path::PathBuf::from)
            .or_else(|| env("APPDATA").map(std::path::PathBuf::from))
            .or_else(|| env("HOME").map(|h| std::path::PathBuf::from(h).join(".config")));
        Self {
            folder: base.map(|b| b.join("pixelstep").join("code")),
        }
    }

    /// The code kept for lesson `id`, if any.
    pub fn load(&self, id: &str) -> Option<String> {
        #[cfg(target_arch = "wasm32")]
        {
            storage()?.get_item(&key(id)).ok().flatten()
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            std::fs::read_to_string(self.folder.as_ref()?.join(format!("{id}.rhai"))).ok()
        }
    }

    /// Keeps `code` for lesson `id`; says why not when it cannot.
    pub fn save(&self, id: &str, code: &str) -> Result<(), String> {
        #[cfg(target_arch = "wasm32")]
        {
            let storage = storage().ok_or("the browser gives this page no local storage")?;
            storage
                .set_item(&key(id), code)
                .map_err(|_| "the browser's local storage is full or switched off".to_owned())
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let Some(folder) = &self.folder else {
                return Ok(());
            };
            std::fs::create_dir_all(folder)
                .and_then(|()| std::fs::write(folder.join(format!("{id}.rhai")), code))
                .map_err(|e| format!("could not keep your code in {}: {e}", folder.display()))
        }
    }
}

/// The local storage key of lesson `id`'s code.
#[cfg(target_arch = "wasm32")]
fn key(id: &str) -> String {
    format!("pixelstep.code.{id}")
}

/// The page's local storage, where it has one.
#[cfg(target_arch = "wasm32")]
fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}
