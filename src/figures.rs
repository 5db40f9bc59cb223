//! The figures a user can save as PNG (the 3D view and each analysis's plot): where each was
//! drawn in the last frame, and a screenshot of the next frame cut to that rectangle. The
//! browser encodes the PNG itself (a 2D canvas); natively the `png` crate does.

use std::sync::{Arc, Mutex};

use eframe::egui;

use crate::i18n::tx;
use crate::notice::Said;

/// A figure that can be saved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figure {
    /// The 3D view.
    View,
    /// The sweep's plot.
    Sweep,
    /// The error map with its colour bar.
    Map,
    /// The budget's histograms.
    Budget,
    /// The housing's plots and cross-section.
    Housing,
    /// The calibration's residuals and correlation map.
    Calibration,
}

impl Figure {
    /// Every figure.
    pub const ALL: [Self; 6] = [
        Self::View,
        Self::Sweep,
        Self::Map,
        Self::Budget,
        Self::Housing,
        Self::Calibration,
    ];

    /// Its name (`fluxgateLab.export('png:map')`, the file's name).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::View => "view",
            Self::Sweep => "sweep",
            Self::Map => "map",
            Self::Budget => "budget",
            Self::Housing => "housing",
            Self::Calibration => "calibration",
        }
    }

    /// The Export menu's item that saves it (English; translated where it is shown).
    #[must_use]
    pub const fn menu_item(self) -> &'static str {
        match self {
            Self::View => tx("PNG of the view"),
            Self::Sweep => tx("PNG of the sweep"),
            Self::Map => tx("PNG of the map"),
            Self::Budget => tx("PNG of the budget"),
            Self::Housing => tx("PNG of the housing"),
            Self::Calibration => tx("PNG of the calibration"),
        }
    }

    /// Why it cannot be taken while its panel is closed (English; translated where shown).
    const fn not_on_screen(self) -> &'static str {
        match self {
            Self::View => tx("the view is not on screen: open its panel first"),
            Self::Sweep => tx("the sweep is not on screen: open its panel first"),
            Self::Map => tx("the map is not on screen: open its panel first"),
            Self::Budget => tx("the budget is not on screen: open its panel first"),
            Self::Housing => tx("the housing is not on screen: open its panel first"),
            Self::Calibration => {
                tx("the calibration's results are not on screen: fit, on its tab, first")
            }
        }
    }

    /// The file it is saved as.
    #[must_use]
    pub fn file_name(self) -> String {
        format!("fluxgate-{}.png", self.name())
    }
}

/// A screenshot on its way: which figure, where it was, and the slot the integration fills.
struct Pending {
    figure: Figure,
    rect: egui::Rect,
    pixels_per_point: f32,
    image: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
}

/// Where the figures were drawn, and the screenshot asked for, if one is.
#[derive(Default)]
pub struct Figures {
    rects: [Option<egui::Rect>; Figure::ALL.len()],
    pending: Option<Pending>,
}

impl Figures {
    /// Forgets where the figures were drawn: at the start of a frame, so that only what the
    /// last frame drew can be taken (a figure of a tab not shown is refused by name, not cut
    /// out of whatever is on screen where it once was).
    pub fn begin_frame(&mut self) {
        self.rects = [None; Figure::ALL.len()];
    }

    /// Notes where `figure` was drawn this frame (points); the picture takes a margin of
    /// four points around it, so that nothing at its edge (an axis label) is cut.
    pub fn record(&mut self, figure: Figure, rect: egui::Rect) {
        self.rects[figure as usize] = Some(rect.expand(4.0));
    }

    /// Asks for a screenshot of the next frame, to cut `figure` out of.
    ///
    /// # Errors
    /// When `figure` has not been drawn (its panel is closed), or a screenshot is on its way
    /// (in English and in `lang`).
    pub fn request(&mut self, ctx: &egui::Context, figure: Figure) -> Result<(), Said> {
        if self.pending.is_some() {
            return Err(Said::tr(tx("a picture is already being taken")));
        }
        let rect = self.rects[figure as usize]
            .filter(|r| r.width() >= 1.0 && r.height() >= 1.0)
            .ok_or_else(|| Said::tr(figure.not_on_screen()))?;
        let image = Arc::new(Mutex::new(None));
        let slot = Arc::clone(&image);
        let repaint = ctx.clone();
        ctx.request_screenshot(move |shot| {
            if let Ok(mut slot) = slot.lock() {
                *slot = Some(shot);
            }
            repaint.request_repaint();
        });
        self.pending = Some(Pending {
            figure,
            rect,
            pixels_per_point: ctx.pixels_per_point(),
            image,
        });
        Ok(())
    }

    /// Whether a screenshot is on its way.
    #[must_use]
    pub const fn is_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// The figure asked for, cut out of its screenshot, once the screenshot has arrived.
    pub fn take_finished(&mut self) -> Option<(Figure, egui::ColorImage)> {
        let pending = self.pending.as_ref()?;
        let shot = pending.image.lock().ok()?.take()?;
        let pending = self.pending.take()?;
        let cut = shot.region(&pending.rect, Some(pending.pixels_per_point));
        Some((pending.figure, cut))
    }
}

/// `image` as a PNG file (8-bit RGBA).
///
/// # Errors
/// The encoder's message.
#[cfg(not(target_arch = "wasm32"))]
pub fn encode_png(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = image.size.map(|n| u32::try_from(n).unwrap_or(u32::MAX));
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, w, h);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    let rgba: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(egui::Color32::to_srgba_unmultiplied)
        .collect();
    writer.write_image_data(&rgba).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(bytes)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn a_png_decodes_to_the_same_pixels() {
        let pixels: Vec<egui::Color32> = (0..12u8)
            .map(|i| egui::Color32::from_rgb(i * 20, 255 - i * 20, i))
            .collect();
        let image = egui::ColorImage::new([4, 3], pixels.clone());
        let bytes = encode_png(&image).unwrap();
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .unwrap();
        let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buffer).unwrap();
        assert_eq!((info.width, info.height), (4, 3));
        let expected: Vec<u8> = pixels.iter().flat_map(egui::Color32::to_array).collect();
        assert_eq!(&buffer[..info.buffer_size()], &expected[..]);
    }
}
