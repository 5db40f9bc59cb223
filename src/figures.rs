//! The figures a user can save as PNG (the 3D view and each analysis's plot), whichever tab
//! is shown: where each was drawn this frame, whether all of it could be seen, and a
//! screenshot cut to that rectangle once a frame has drawn it whole (on top of the window
//! when its tab is not shown: [`Figures::on_top`]). The browser encodes the PNG itself (a 2D
//! canvas); natively the `png` crate does.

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

    /// Why it could not be drawn to be taken (English; translated where shown).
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
    on_top: bool,
}

/// A figure asked for and not yet shot: drawn where it is, or on top of the window
/// ([`Figures::on_top`]) until it has been drawn whole at the same place twice.
#[derive(Clone, Copy, Debug)]
struct Wanted {
    figure: Figure,
    on_top: bool,
    last: Option<egui::Rect>,
    frames: u16,
    computing: u16,
}

/// Frames a figure asked for may take to be drawn whole before it is refused.
const FRAMES_TO_DRAW: u16 = 8;
/// Frames a figure may take to be computed (a map refined, a curve filled in) before it is
/// refused: a minute at 30 frames a second.
const FRAMES_TO_COMPUTE: u16 = 1800;

/// Where a figure was drawn this frame, and whether all of it could be seen.
#[derive(Clone, Copy, Debug)]
struct Drawn {
    rect: egui::Rect,
    whole: bool,
}

/// The last picture taken: which figure, where on screen (points), its size in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Taken {
    /// The figure.
    pub figure: Figure,
    /// Where it was cut from (points, with the margin).
    pub rect: egui::Rect,
    /// The picture's size, pixels.
    pub size: [usize; 2],
    /// Whether it was drawn on top of the window for the picture (its tab was not shown, or
    /// not all of it could be seen there).
    pub on_top: bool,
}

/// Where the figures were drawn, and the screenshot asked for, if one is.
///
/// A figure is taken whichever tab is shown: if the last frame did not draw all of it where
/// it can be seen, the shell draws its tab on top of the window ([`Figures::on_top`]) for the
/// frames the screenshot takes (two or three), and the user's tab stays as it was.
#[derive(Default)]
pub struct Figures {
    rects: [Option<Drawn>; Figure::ALL.len()],
    incomplete: [bool; Figure::ALL.len()],
    wanted: Option<Wanted>,
    pending: Option<Pending>,
    /// The last picture taken.
    pub taken: Option<Taken>,
    /// Natively: keep the pictures (in [`Figures::taken`]) instead of saving them to the
    /// working directory (for tests).
    pub keep_in_memory: bool,
}

impl Figures {
    /// Forgets where the figures were drawn: at the start of a frame, so that only what this
    /// frame draws can be taken (never a cut of whatever is now where a figure once was).
    pub fn begin_frame(&mut self) {
        self.rects = [None; Figure::ALL.len()];
        self.incomplete = [false; Figure::ALL.len()];
    }

    /// Notes that `figure`, drawn this frame, is still being computed: its picture waits.
    pub fn incomplete(&mut self, figure: Figure) {
        self.incomplete[figure as usize] = true;
    }

    /// Notes where `figure` was drawn this frame (points) and whether all of it could be seen
    /// (`whole`); the picture takes a margin of four points around it, so that nothing at its
    /// edge (an axis label) is cut.
    pub fn record(&mut self, figure: Figure, rect: egui::Rect, whole: bool) {
        self.rects[figure as usize] = Some(Drawn {
            rect: rect.expand(4.0),
            whole,
        });
    }

    /// Asks for a picture of `figure`: taken once a frame has drawn all of it (on top of the
    /// window if its tab is not shown), and saved when it arrives.
    ///
    /// # Errors
    /// When a picture is already being taken (in English and in `lang`).
    pub fn request(&mut self, figure: Figure) -> Result<(), Said> {
        if self.is_pending() {
            return Err(Said::tr(tx("a picture is already being taken")));
        }
        self.wanted = Some(Wanted {
            figure,
            on_top: false,
            last: None,
            frames: 0,
            computing: 0,
        });
        Ok(())
    }

    /// After the panels have drawn: whether the figure asked for must be drawn on top of the
    /// window this frame (its tab is not shown, or not all of it can be seen there). Once it
    /// is, it stays on top until its picture has arrived. The 3D view is never drawn on top.
    pub fn on_top(&mut self) -> Option<Figure> {
        if let Some(p) = &self.pending {
            return p.on_top.then_some(p.figure);
        }
        let wanted = self.wanted.as_mut()?;
        if !wanted.on_top && wanted.figure != Figure::View {
            let drawn = self.rects[wanted.figure as usize];
            wanted.on_top = !drawn.is_some_and(|d| d.whole);
        }
        wanted.on_top.then_some(wanted.figure)
    }

    /// At the end of a frame: asks for the screenshot once the figure wanted has been drawn
    /// whole, computed to the end, at the same place in two frames running (a new tab settles
    /// its layout in its first frame); refuses it by name when it has not been in a few frames
    /// (or, while it is being computed, in a minute).
    ///
    /// # Errors
    /// Why the figure could not be taken (in English and in `lang`).
    pub fn end_frame(&mut self, ctx: &egui::Context) -> Result<(), Said> {
        let Some(wanted) = self.wanted.as_mut() else {
            return Ok(());
        };
        if self.incomplete[wanted.figure as usize] {
            wanted.last = None;
            wanted.computing += 1;
            if wanted.computing < FRAMES_TO_COMPUTE {
                ctx.request_repaint();
                return Ok(());
            }
            self.wanted = None;
            return Err(Said::tr(tx(
                "the figure is still being computed: ask again when it is done",
            )));
        }
        let drawn = self.rects[wanted.figure as usize]
            .filter(|d| d.whole && d.rect.width() >= 1.0 && d.rect.height() >= 1.0);
        let settled = drawn.filter(|d| wanted.last == Some(d.rect));
        if let Some(d) = settled {
            let (figure, on_top) = (wanted.figure, wanted.on_top);
            self.wanted = None;
            self.shoot(ctx, figure, d.rect.intersect(ctx.content_rect()), on_top);
            return Ok(());
        }
        wanted.last = drawn.map(|d| d.rect);
        wanted.frames += 1;
        if wanted.frames < FRAMES_TO_DRAW {
            ctx.request_repaint();
            return Ok(());
        }
        let figure = wanted.figure;
        let seen = self.rects[figure as usize].is_some();
        self.wanted = None;
        Err(if seen {
            Said::tr(tx(
                "the figure does not fit in the window: make the window taller",
            ))
        } else {
            Said::tr(figure.not_on_screen())
        })
    }

    fn shoot(&mut self, ctx: &egui::Context, figure: Figure, rect: egui::Rect, on_top: bool) {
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
            on_top,
        });
    }

    /// Whether a picture has been asked for and not yet arrived.
    #[must_use]
    pub const fn is_pending(&self) -> bool {
        self.pending.is_some() || self.wanted.is_some()
    }

    /// The figure asked for, cut out of its screenshot, once the screenshot has arrived.
    pub fn take_finished(&mut self) -> Option<(Figure, egui::ColorImage)> {
        let pending = self.pending.as_ref()?;
        let shot = pending.image.lock().ok()?.take()?;
        let pending = self.pending.take()?;
        let cut = shot.region(&pending.rect, Some(pending.pixels_per_point));
        self.taken = Some(Taken {
            figure: pending.figure,
            rect: pending.rect,
            size: cut.size,
            on_top: pending.on_top,
        });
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
