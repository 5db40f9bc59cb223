//! Under the readouts: the driller's toolfaces beside the paper's φ and α + φ, and, where the
//! orientation or the layout is near one of the model's singular places, what is happening
//! there — with the numbers (from [`fluxgate_review::conventions`]) that show it.

use eframe::egui::{self, RichText};
use fluxgate_model::{Angle, LayoutError, Method};
use fluxgate_review::conventions::{Conditioning, Toolfaces};

use crate::format::{WARN, on_theme};
use crate::i18n::Lang;
use crate::readout::{Problem, Readout};

/// Below this inclination (and above 180° minus it) the section explains the vertical.
pub const NEAR_VERTICAL_DEG: f64 = 5.0;
/// Above this |dip| it explains the magnetic pole.
pub const NEAR_POLE_DEG: f64 = 80.0;

/// The singular place the lab is at or near, if any (the first that applies).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Place {
    /// A degenerate believed layout: no method can recover the field.
    Degenerate(LayoutError),
    /// θ within [`NEAR_VERTICAL_DEG`] of 0.
    NearVertical,
    /// θ within [`NEAR_VERTICAL_DEG`] of 180°.
    NearUp,
    /// |ν| above [`NEAR_POLE_DEG`].
    NearPole,
}

impl Place {
    /// Where `readout` is.
    #[must_use]
    pub fn of(readout: &Readout) -> Option<Self> {
        let exact = readout.solution(Method::Exact)?;
        if let Some(Problem::Layout(
            e @ (LayoutError::ParallelAxes { .. } | LayoutError::CoplanarAxes { .. }),
        )) = exact.error
        {
            return Some(Self::Degenerate(e));
        }
        let theta = readout.orientation.zenith.degrees();
        if theta < NEAR_VERTICAL_DEG {
            Some(Self::NearVertical)
        } else if theta > 180.0 - NEAR_VERTICAL_DEG {
            Some(Self::NearUp)
        } else if readout.dip.degrees().abs() > NEAR_POLE_DEG {
            Some(Self::NearPole)
        } else {
            None
        }
    }
}

fn degrees(a: Angle) -> String {
    format!("{:.3}", a.full_turn_degrees())
}

/// The section: toolfaces always, a singular place's explanation when near one.
pub fn ui(lang: Lang, ui: &mut egui::Ui, readout: &Readout) {
    let g = readout.readings.gravity;
    let m = readout
        .solution(Method::Exact)
        .and_then(|s| s.field_in_body.ok());
    if let Some(place) = Place::of(readout) {
        let text = explain(lang, place, readout, m.and_then(|m| Conditioning::at(g, m)));
        ui.add_space(6.0);
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.label(
                RichText::new(lang.tr("A singular place"))
                    .strong()
                    .color(on_theme(WARN, ui)),
            );
            ui.label(text);
        });
    }
    ui.add_space(6.0);
    egui::CollapsingHeader::new(lang.tr("Toolface: the driller's conventions"))
        .id_salt("toolfaces")
        .show(ui, |ui| {
            toolfaces(ui, lang, readout, m.and_then(|m| Toolfaces::of(g, m)));
        });
}

/// What happens at `place`, with this orientation's numbers.
fn explain(lang: Lang, place: Place, readout: &Readout, c: Option<Conditioning>) -> String {
    let theta = format!("{:.3}", readout.orientation.zenith.degrees());
    let toolface = degrees(readout.orientation.azimuth + readout.orientation.visir);
    match place {
        Place::Degenerate(e) => lang.fill(
            "{} The cores drawn in red in the view are the axes that coincide.",
            &[&crate::messages::layout_error(lang, &e)],
        ),
        Place::NearVertical => match c {
            // A first-order figure past a half turn says only that α and φ are lost.
            Some(c) if c.azimuth_per_gravity >= 180.0 || c.visir_per_gravity >= 180.0 => lang
                .fill(
                    "Near vertical (θ = {}°) α and φ dissolve: an error of 1 % of |g| in the \
                     accelerometers can turn α and φ any way at all (a first-order figure of \
                     over 180°), while α + φ (the magnetic toolface, {}°) moves by at most {}°. \
                     Drillers therefore steer by the magnetic toolface below a few degrees of \
                     inclination and by the gravity toolface above.",
                    &[&theta, &toolface, &format!("{:.3}", c.toolface_per_error)],
                ),
            Some(c) => lang.fill(
                "Near vertical (θ = {}°) α and φ dissolve: an error of 1 % of |g| in the \
                 accelerometers moves α by up to {}° and φ by up to {}°, growing like \
                 1 / sin θ as θ goes to 0, while α + φ (the magnetic toolface, {}°) moves by at most \
                 {}°. Drillers therefore steer by the magnetic toolface below a few degrees \
                 of inclination and by the gravity toolface above.",
                &[
                    &theta,
                    &format!("{:.2}", c.azimuth_per_gravity),
                    &format!("{:.2}", c.visir_per_gravity),
                    &toolface,
                    &format!("{:.3}", c.toolface_per_error),
                ],
            ),
            None => lang.fill(
                "Vertical (θ = {}°): α and φ are not defined, only their sum α + φ = {}°, \
                 the magnetic toolface.",
                &[&theta, &toolface],
            ),
        },
        Place::NearUp => lang.fill(
            "Near straight up (θ = {}°): here only φ − α stays defined (the tool's x_b seen \
             from below turns the other way); α, φ and α + φ dissolve.",
            &[&theta],
        ),
        Place::NearPole => {
            let dip = readout.dip;
            let horizontal = format!("{:.4}", dip.cos().abs());
            match c {
                Some(c) if c.azimuth_per_field >= 180.0 => lang.fill(
                    "Near a magnetic pole (ν = {}°) the horizontal field is only cos ν = {} of \
                     the total, about an error of 1 % of |m| or less: such an error can turn α \
                     any way at all (a first-order figure of over 180°). At the pole itself \
                     there is no azimuth at all.",
                    &[&format!("{:.2}", dip.degrees()), &horizontal],
                ),
                Some(c) => lang.fill(
                    "Near a magnetic pole (ν = {}°) the horizontal field is only cos ν = {} of \
                     the total: an error of 1 % of |m| moves α by up to {}°, growing like \
                     1 / cos ν. At the pole itself there is no azimuth at all.",
                    &[
                        &format!("{:.2}", dip.degrees()),
                        &horizontal,
                        &format!("{:.2}", c.azimuth_per_field),
                    ],
                ),
                None => lang.fill(
                    "At a magnetic pole (ν = {}°): no horizontal field, so no azimuth; θ and \
                     φ are still defined.",
                    &[&format!("{:.2}", dip.degrees())],
                ),
            }
        }
    }
}

/// The toolfaces' grid.
fn toolfaces(ui: &mut egui::Ui, lang: Lang, readout: &Readout, t: Option<Toolfaces>) {
    let Some(t) = t else {
        ui.label(lang.tr(
            "Undefined here: the gravity toolfaces need gravity across the tool (θ not 0 or \
             180°).",
        ));
        return;
    };
    let o = &readout.orientation;
    egui::Grid::new("toolfaces").striped(true).show(ui, |ui| {
        let rows = [
            (
                lang.tr(
                    "gravity toolface (from the high side to x_b, clockwise looking down-hole)",
                ),
                degrees(t.gravity_high_side),
                lang.fill("= φ = {}°", &[&degrees(o.visir)]),
            ),
            (
                lang.tr("welleng sensor_to_survey: atan2(g_y, g_x)"),
                degrees(t.welleng),
                lang.tr("= 180° − φ").to_owned(),
            ),
            (
                lang.tr("magnetic toolface (from north across the tool to x_b): atan2(−m_y, m_x)"),
                degrees(t.magnetic),
                lang.fill(
                    "α + φ = {}° (equal at θ = 0)",
                    &[&degrees(o.azimuth + o.visir)],
                ),
            ),
        ];
        for (name, value, relation) in rows {
            ui.label(name);
            ui.monospace(format!("{value}°"));
            ui.label(relation);
            ui.end_row();
        }
    });
    ui.label(
        RichText::new(lang.tr(
            "Sources and derivations: docs/model.md, 'Toolface conventions'. The paper's φ is \
             the driller's gravity toolface of the x_b axis.",
        ))
        .small()
        .weak(),
    );
}

#[cfg(test)]
mod tests {
    use fluxgate_model::Method;
    use fluxgate_review::conventions::Conditioning;

    use super::{Place, explain};
    use crate::i18n::Lang;
    use crate::params::Params;
    use crate::readout::Readout;

    /// The box's first-order figure where it means something, and no "up to 508.33°" where
    /// it does not (by the north magnetic pole, ν from the place): an angle's error is at most
    /// a half turn.
    #[test]
    fn near_a_pole_a_figure_past_a_half_turn_says_the_azimuth_is_lost() {
        for (dip, lost) in [(88.0, false), (89.99, true)] {
            let readout = Readout::compute(&Params {
                dip,
                ..Params::default()
            });
            let m = readout
                .solution(Method::Exact)
                .and_then(|s| s.field_in_body.ok())
                .unwrap();
            let c = Conditioning::at(readout.readings.gravity, m).unwrap();
            assert_eq!(c.azimuth_per_field >= 180.0, lost, "{dip}: {c:?}");
            assert_eq!(Place::of(&readout), Some(Place::NearPole));
            for lang in [Lang::En, Lang::Ru] {
                let text = explain(lang, Place::NearPole, &readout, Some(c));
                let figure = format!("{:.2}", c.azimuth_per_field);
                assert_eq!(text.contains(&figure), !lost, "{dip} {lang:?}: {text}");
            }
        }
    }
}
