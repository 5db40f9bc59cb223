//! The notices — what an address, a `set()` call, a file or an export reported — floating
//! over the 3D view's lower right corner, so that nothing under them moves when one comes or
//! goes. Each is dismissed by its ×, or goes by itself after a while: news sooner than
//! problems.

use eframe::egui::{self, Color32, RichText};

use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::notice::{Notice, NoticeKind};

/// How long a notice stays, seconds: news ([`NoticeKind::Done`]), and a problem.
pub const SHOWN_FOR_S: [f64; 2] = [10.0, 30.0];

/// The notices, over the lower right corner of `over` (the 3D view), newest at the bottom.
pub fn ui(ctx: &LabCtx<'_>, egui_ctx: &egui::Context, over: egui::Rect) {
    let lang = ctx.lang;
    let now = egui_ctx.input(|i| i.time);
    let mut notices = ctx.outbox.notices();
    notices.0.retain_mut(|n| {
        let since = *n.shown_since.get_or_insert(now);
        now - since < lifetime(n.kind)
    });
    if notices.is_empty() {
        return;
    }
    let soonest = notices
        .iter()
        .map(|n| lifetime(n.kind) - (now - n.shown_since.unwrap_or(now)))
        .fold(f64::INFINITY, f64::min);
    #[allow(clippy::cast_possible_truncation)] // seconds, far below f32's range
    egui_ctx.request_repaint_after(std::time::Duration::from_secs_f32(soonest.max(0.05) as f32));
    let width = (over.width() - 16.0).clamp(160.0, 380.0);
    let mut dismissed = None;
    egui::Area::new(egui::Id::unique("notices"))
        .order(egui::Order::Foreground)
        .pivot(egui::Align2::RIGHT_BOTTOM)
        .fixed_pos(over.right_bottom() - egui::vec2(8.0, 8.0))
        .constrain_to(over)
        .show(egui_ctx, |ui| {
            ui.set_max_width(width);
            for (i, n) in notices.iter().enumerate() {
                if notice(ui, n, lang) {
                    dismissed = Some(i);
                }
            }
        });
    if let Some(i) = dismissed {
        notices.0.remove(i);
    }
}

/// How long a notice of `kind` stays, seconds.
fn lifetime(kind: NoticeKind) -> f64 {
    SHOWN_FOR_S[usize::from(kind != NoticeKind::Done)]
}

/// One notice, with the button that dismisses it; whether that was clicked.
fn notice(ui: &mut egui::Ui, notice: &Notice, lang: Lang) -> bool {
    let mut dismissed = false;
    {
        let (fill, heading, footer) = match notice.kind {
            NoticeKind::Partial => (
                Color32::from_rgb(90, 30, 30),
                lang.fill("Problems in the {}:", &[&notice.source.in_lang(lang)]),
                Some(lang.tr("Every other value was applied.")),
            ),
            NoticeKind::Refused => (
                Color32::from_rgb(90, 30, 30),
                lang.fill("Could not use the {}:", &[&notice.source.in_lang(lang)]),
                Some(lang.tr("Nothing was changed.")),
            ),
            NoticeKind::Done => (
                Color32::from_rgb(25, 70, 45),
                // «{}:» in Russian begins with the source's own word («файл …»): a capital.
                crate::messages::capitalise(&lang.fill("The {}:", &[&notice.source.in_lang(lang)])),
                None,
            ),
        };
        egui::Frame::new()
            .fill(fill)
            .inner_margin(6.0)
            .corner_radius(4.0)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.label(RichText::new(heading).strong().color(Color32::WHITE));
                    if ui
                        // Its own dark fill: the theme's button fill is light in the light
                        // theme, where a white × on it could not be seen.
                        .add(
                            egui::Button::new(RichText::new("×").color(Color32::WHITE))
                                .small()
                                .fill(Color32::from_black_alpha(90)),
                        )
                        .on_hover_text(lang.tr("Dismiss"))
                        .clicked()
                    {
                        dismissed = true;
                    }
                });
                for line in &notice.lines {
                    let line = line.in_lang(lang);
                    ui.label(RichText::new(format!("• {line}")).color(Color32::WHITE));
                }
                if let Some(footer) = footer {
                    ui.label(RichText::new(footer).color(Color32::LIGHT_GRAY));
                }
            });
    }
    dismissed
}

#[cfg(test)]
mod tests {
    use crate::i18n::Lang;
    use crate::messages::capitalise as capitalised;

    #[test]
    fn a_done_notice_begins_with_a_capital_in_either_language() {
        let source = crate::notice::file_source(Lang::Ru, "fluxgate-sweep.png");
        assert_eq!(
            capitalised(&Lang::Ru.fill("The {}:", &[&source])),
            "Файл `fluxgate-sweep.png`:"
        );
        assert_eq!(capitalised("The file `a`:"), "The file `a`:");
        assert_eq!(capitalised(""), "");
    }
}
