//! The place on Earth under egui_kittest: the section shows WMM2025's numbers, the dip follows
//! the place when switched to (named places too), the true azimuth is α + D, and a place or
//! date outside the model is named and leaves the dip as it was.
#![allow(clippy::float_cmp)] // the dip must be WMM's, exactly

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_review::place::{Place, field_at};

fn new_harness(query: &str) -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 1400.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run_steps(2);
    harness.state_mut().apply_query(query);
    harness.run_steps(2);
    harness.get_by_label("Place on Earth (WMM2025)").click();
    harness.run_steps(3);
    harness
}

fn wmm(lat: f64, lon: f64, date: (i32, u8, u8)) -> fluxgate_review::place::PlaceField {
    field_at(&Place {
        latitude_deg: lat,
        longitude_deg: lon,
        altitude_km: 0.0,
        date,
    })
    .unwrap()
}

#[test]
fn the_section_shows_the_models_field_and_the_true_azimuth() {
    let harness = new_harness("#alpha=30");
    let f = wmm(61.25, 73.4, (2026, 1, 1));
    // Each quantity a label of its own, kept whole, in one row.
    let labels = [
        format!("D {:+.2}°", f.declination_deg),
        format!("ν {:.2}°", f.dip_deg),
        format!("F {:.0} nT", f.total_nt),
        format!("H {:.0} nT", f.horizontal_nt),
        format!("Z {:.0} nT", f.vertical_nt),
    ];
    let rects: Vec<_> = labels
        .iter()
        .map(|l| harness.get_by_label(l).rect())
        .collect();
    for (l, r) in labels.iter().zip(&rects) {
        assert!(r.height() < 20.0, "{l} on one line: {r:?}");
    }
    harness.get_by_label_contains(&format!(
        "True azimuth α + D (D = {:+.2}° at the place): true {:.3}°",
        f.declination_deg,
        30.0 + f.declination_deg
    ));
    assert_eq!(
        harness.state().state.params.dip,
        70.0,
        "the slider's until switched"
    );
}

#[test]
fn the_dip_follows_the_place_when_switched_to() {
    let mut harness = new_harness("");
    harness
        .get_by_role_and_label(Role::CheckBox, "ν from the place")
        .click();
    harness.run_steps(3);
    assert_eq!(
        harness.state().state.params.dip,
        wmm(61.25, 73.4, (2026, 1, 1)).dip_deg
    );
    harness.get_by_label("Named places").click();
    harness.run_steps(2);
    harness.get_by_label("Prudhoe Bay, Alaska").click();
    harness.run_steps(3);
    assert_eq!(
        harness.state().state.params.dip,
        wmm(70.26, -148.6, (2026, 1, 1)).dip_deg
    );
    // The address carries it all.
    let query = fluxgate_lab::address::to_query(&harness.state().state);
    assert!(
        query.contains("lat=70.26")
            && query.contains("lon=-148.6")
            && query.contains("dip_from_place=1"),
        "{query}"
    );
    // By the north magnetic pole: the blackout zone is said.
    harness.state_mut().apply_query("lat=85.8&lon=139");
    harness.run_steps(3);
    harness.get_by_label_contains("Blackout zone: H under 2000 nT");
}

#[test]
fn a_place_or_date_outside_the_model_is_named_and_changes_nothing() {
    let mut harness = new_harness("#dip_from_place=1");
    let dip = harness.state().state.params.dip;
    harness.state_mut().apply_query("date=2031-01-01");
    harness.run_steps(3);
    harness.get_by_label_contains("2031-01-01 is outside WMM2025's span, 2025-01-01 to 2029-12-31");
    assert_eq!(harness.state().state.params.dip, dip, "the dip stays");
    for bad in [
        "lat=91",
        "lon=500",
        "date=2026-02-30",
        "date=tomorrow",
        "alt_km=-5",
    ] {
        harness.state_mut().apply_query(bad);
        harness.run_steps(2);
        let key = bad.split('=').next().unwrap();
        let message = harness.state().notices()[0]
            .lines_in(fluxgate_lab::i18n::Lang::En)
            .join(" ");
        assert!(message.contains(&format!("`{key}`")), "{bad}: {message}");
    }
    assert_eq!(
        harness.state().state.place.date,
        (2031, 1, 1),
        "bad dates left the last good one"
    );
}

/// Types `text` into the number field labelled `label` and presses Enter.
fn type_into(harness: &mut Harness<'_, FluxgateLab>, label: &str, text: &str) {
    harness
        .get_by_role_and_label(Role::SpinButton, label)
        .click();
    harness.run_steps(2);
    harness
        .input_mut()
        .events
        .push(egui::Event::Text(text.to_owned()));
    harness.run_steps(1);
    harness.key_press(egui::Key::Enter);
    harness.run_steps(2);
}

#[test]
fn a_typed_longitude_wraps_a_latitude_is_clamped_and_text_is_refused_each_said() {
    let mut harness = new_harness("");
    type_into(&mut harness, "lon", "400");
    assert_eq!(
        harness.state().state.place.longitude,
        40.0,
        "a full turn on"
    );
    harness.get_by_label_contains("400° is the same direction as 40°");
    type_into(&mut harness, "lat", "100");
    assert_eq!(harness.state().state.place.latitude, 90.0, "the pole");
    harness.get_by_label_contains("100° is outside the range: set to 90°");
    type_into(&mut harness, "alt", "high");
    assert_eq!(harness.state().state.place.altitude_km, 0.0, "unchanged");
    harness.get_by_label_contains("“high” is not a number: nothing changed");
}
