//! The last state, kept between visits: the address of the whole plain state
//! ([`crate::address`]) in the browser's `localStorage`, natively in a file under the user's
//! configuration directory. Kept in the address's form so that a stored state is checked
//! exactly as a link is, and an old one opens as an old link does.
//!
//! On start: the address wins when it holds anything; otherwise the stored state comes back.

/// The key in `localStorage`.
#[cfg(target_arch = "wasm32")]
const KEY: &str = "fluxgate-lab.state";

/// The stored state's address, if there is one.
#[must_use]
pub fn load() -> Option<String> {
    #[cfg(target_arch = "wasm32")]
    {
        local_storage()?.get_item(KEY).ok().flatten()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        std::fs::read_to_string(native_path()?).ok()
    }
}

/// Stores `query` as the last state. Failing to store (private browsing, a full disk) is not
/// worth interrupting anyone for: the state is still in the address.
pub fn save(query: &str) {
    #[cfg(target_arch = "wasm32")]
    if let Some(storage) = local_storage() {
        let _ = storage.set_item(KEY, query);
    }
    #[cfg(not(target_arch = "wasm32"))]
    if let Some(path) = native_path() {
        if let Some(dir) = path.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        let _ = std::fs::write(path, query);
    }
}

/// Forgets the stored state.
pub fn clear() {
    #[cfg(target_arch = "wasm32")]
    if let Some(storage) = local_storage() {
        let _ = storage.remove_item(KEY);
    }
    #[cfg(not(target_arch = "wasm32"))]
    if let Some(path) = native_path() {
        let _ = std::fs::remove_file(path);
    }
}

#[cfg(target_arch = "wasm32")]
fn local_storage() -> Option<eframe::web_sys::Storage> {
    eframe::web_sys::window()?.local_storage().ok().flatten()
}

/// `$XDG_CONFIG_HOME/fluxgate-lab/state`, else `~/.config/fluxgate-lab/state` (on Windows
/// `%APPDATA%\fluxgate-lab\state`).
#[cfg(not(target_arch = "wasm32"))]
fn native_path() -> Option<std::path::PathBuf> {
    let base = std::env::var_os("XDG_CONFIG_HOME")
        .map(std::path::PathBuf::from)
        .or_else(|| std::env::var_os("APPDATA").map(std::path::PathBuf::from))
        .or_else(|| {
            std::env::var_os("HOME").map(|h| std::path::PathBuf::from(h).join(".config"))
        })?;
    Some(base.join("fluxgate-lab").join("state"))
}
