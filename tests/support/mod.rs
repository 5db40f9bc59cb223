//! What the UI tests share: a file dropped onto the window, as a window system hands it over.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use eframe::egui;
use egui_kittest::Harness;
use fluxgate_lab::FluxgateLab;

/// A file as a window system hands it over when dropped.
#[derive(Debug)]
pub struct Dropped {
    /// Where it was.
    pub path: PathBuf,
    /// Its contents.
    pub bytes: Vec<u8>,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.path
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

/// Drops a text file called `name` onto the lab and runs three frames.
pub fn drop_file(harness: &mut Harness<'_, FluxgateLab>, name: &str, text: &str) {
    harness.input_mut().dropped_files.push(Arc::new(Dropped {
        path: PathBuf::from("/tmp").join(name),
        bytes: text.as_bytes().to_vec(),
    }));
    harness.run_steps(3);
}
