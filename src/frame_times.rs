//! The app's own CPU time per frame, split into its parts: what `fluxgateLab.frameTimes()`
//! reports and the end-to-end budgets are measured from.

/// One frame's CPU time in [`eframe::App::ui`] (all of egui's passes of that frame), split
/// into its parts, for the budget measurement.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameTime {
    /// egui's frame number.
    pub frame: u64,
    /// Passes egui ran for this frame (2 when a layout change asked for a second pass).
    pub passes: u32,
    /// Total milliseconds: UI, model and scene update.
    pub total_ms: f64,
    /// Of which the side panel of sliders.
    pub controls_ms: f64,
    /// Of which the readouts (including the model's recomputation).
    pub readouts_ms: f64,
    /// Of which the 3D view (scene description, GPU snapshot, labels).
    pub view_ms: f64,
    /// Of which the page glue (address bar, bookkeeping) around the panels.
    pub glue_ms: f64,
    /// Whether any parameter changed during the frame (e.g. a slider moved).
    pub changed: bool,
    /// eframe's own figure for the *previous* frame: all of its CPU time, including egui's
    /// tessellation and the submission of the paint (`None` on the first frame).
    pub eframe_previous_ms: Option<f64>,
}

/// The last [`FrameTimes::KEEP`] frames' [`FrameTime`]s.
#[derive(Clone, Debug, Default)]
pub struct FrameTimes {
    samples: Vec<FrameTime>,
}

impl FrameTimes {
    /// How many frames are kept.
    pub const KEEP: usize = 600;

    /// Adds one pass's times, merging passes of the same frame.
    pub(crate) fn push(&mut self, pass: FrameTime) {
        if let Some(last) = self.samples.last_mut()
            && last.frame == pass.frame
        {
            last.passes += 1;
            last.total_ms += pass.total_ms;
            last.controls_ms += pass.controls_ms;
            last.readouts_ms += pass.readouts_ms;
            last.view_ms += pass.view_ms;
            last.glue_ms += pass.glue_ms;
            last.changed |= pass.changed;
            return;
        }
        if self.samples.len() == Self::KEEP {
            self.samples.remove(0);
        }
        self.samples.push(pass);
    }

    /// The frames, oldest first.
    #[must_use]
    pub fn samples(&self) -> &[FrameTime] {
        &self.samples
    }

    /// Forgets every sample.
    pub fn clear(&mut self) {
        self.samples.clear();
    }
}
