//! The layout file: a JSON object of the eight layout angles, in degrees (parsed by
//! [`fluxgate_review::layout_file`], which the lab shares).

use std::path::Path;

use fluxgate_model::Layout;

/// Reads and checks the layout in `path`.
///
/// # Errors
/// A message naming the file and the problem: unreadable, or any of
/// [`fluxgate_review::layout_file::parse`]'s.
pub fn read(path: &Path) -> Result<Layout, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read the layout file {}: {e}", path.display()))?;
    fluxgate_review::layout_file::parse(&text)
        .map_err(|e| format!("layout file {}: {e}", path.display()))
}
