//! A plot's legend as a row of its own, under or over the plot rather than in a corner of it:
//! egui_plot's legend box floats over the curves, and in a small plot it hides where they
//! run — the newest live reading at the right edge, a candidate's worst band. Each entry is a
//! stroke of the curve's colour and its name; the row wraps between entries, never inside one.

use eframe::egui::{self, Color32};

/// Draws one entry per `(name, colour)`, wrapped where the panel is narrow. Returns where the
/// row was drawn. Each entry is a label to the accessibility tree (a test finds it by name).
pub fn row<'a>(
    ui: &mut egui::Ui,
    entries: impl IntoIterator<Item = (&'a str, Color32)>,
) -> egui::Rect {
    ui.horizontal_wrapped(|ui| {
        for (name, colour) in entries {
            let galley = ui.painter().layout_no_wrap(
                name.to_owned(),
                egui::TextStyle::Body.resolve(ui.style()),
                ui.visuals().text_color(),
            );
            let size = egui::vec2(24.0 + galley.size().x, galley.size().y);
            let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
            let y = rect.center().y;
            ui.painter().line_segment(
                [
                    egui::pos2(rect.left(), y),
                    egui::pos2(rect.left() + 18.0, y),
                ],
                egui::Stroke::new(2.5, colour),
            );
            ui.painter().galley(
                egui::pos2(rect.left() + 24.0, rect.top()),
                galley,
                Color32::PLACEHOLDER,
            );
            response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, name));
            ui.add_space(8.0);
        }
    })
    .response
    .rect
}
