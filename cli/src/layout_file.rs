//! The layout file: a JSON object of the eight layout angles, in degrees (parsed by
//! [`fluxgate_review::layout_file`], which the lab shares); and the reading of small JSON
//! files (layout, tolerance), capped in size.

use std::io::Read;
use std::path::Path;

use fluxgate_model::Layout;

/// The largest layout or tolerance file read, in bytes: one is a few hundred bytes, and a
/// wrong path (`/dev/urandom`, a log) must not be read for minutes first.
pub const MAX_FILE: u64 = 1 << 20;

/// Reads and checks the layout in `path`.
///
/// # Errors
/// A message naming the file and the problem: unreadable (or larger than [`MAX_FILE`], or
/// not UTF-8), or any of [`fluxgate_review::layout_file::parse`]'s.
pub fn read(path: &Path) -> Result<Layout, String> {
    let text = read_text(path, "layout file")?;
    fluxgate_review::layout_file::parse(&text)
        .map_err(|e| format!("layout file {}: {e}", path.display()))
}

/// The text of the small file `path` (a `what`, for messages).
///
/// # Errors
/// A message naming the file: it cannot be read, is larger than [`MAX_FILE`], or is not
/// UTF-8.
pub fn read_text(path: &Path, what: &str) -> Result<String, String> {
    let cannot = |e: std::io::Error| format!("cannot read the {what} {}: {e}", path.display());
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|file| file.take(MAX_FILE + 1).read_to_end(&mut bytes))
        .map_err(cannot)?;
    if bytes.len() as u64 > MAX_FILE {
        return Err(format!(
            "the {what} {} is larger than 1 MB (one is a few hundred bytes): is it the \
             right file?",
            path.display()
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "the {what} {} is not UTF-8 text (byte {} is not)",
            path.display(),
            e.utf8_error().valid_up_to() + 1
        )
    })
}
