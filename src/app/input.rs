//! The shell's input of its own: the keyboard shortcuts, and controls sized for a mouse or
//! for fingers.

use eframe::egui;

use crate::appearance::Theme;
use crate::arrangement::{Arrangement, Tab};
use crate::camera::OrbitCamera;
use crate::state::UiState;

/// The keyboard shortcuts (none while a text field has the keyboard); `help_open` is whether
/// the help overlay is open (then only `?` works).
pub fn shortcuts(
    state: &mut UiState,
    help_open: &mut bool,
    ctx: &egui::Context,
    arrangement: Arrangement,
    tool_axis: glam::Vec3,
) {
    use egui::{Key, Modifiers};
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    let pressed = |key| ctx.input_mut(|i| i.consume_key(Modifiers::NONE, key));
    if pressed(Key::Questionmark) {
        *help_open = !*help_open;
    }
    if *help_open {
        return;
    }
    let panels = &mut state.panels;
    if pressed(Key::OpenBracket) {
        if arrangement == Arrangement::Narrow {
            panels.tab = Tab::Angles;
        } else {
            panels.controls_open = !panels.controls_open;
        }
    }
    if pressed(Key::CloseBracket) {
        if arrangement == Arrangement::Narrow {
            panels.tab = Tab::Readouts;
        } else {
            panels.readouts_open = !panels.readouts_open;
        }
    }
    let camera = &mut state.camera;
    if pressed(Key::Z) {
        camera.view_along(tool_axis);
    }
    if pressed(Key::S) {
        camera.view_side(tool_axis);
    }
    if pressed(Key::A) {
        camera.view_above();
    }
    if pressed(Key::R) {
        *camera = OrbitCamera::default();
    }
    if pressed(Key::L) {
        state.appearance.lecture = !state.appearance.lecture;
    }
    if pressed(Key::T) {
        let next = match state.appearance.theme(ctx) {
            Theme::Dark => Theme::Light,
            Theme::Light => Theme::Dark,
        };
        state.appearance.theme = Some(next);
    }
}

/// Height of a control, points: egui's default, and for fingers (a phone's layout, or once a
/// touch has been seen) — about 7 mm, the size touch guidelines ask for.
const CONTROL_HEIGHT: [f32; 2] = [20.0, 36.0];

/// Sizes the controls for a mouse or for fingers; only touches the style when that changes.
pub fn set_touch_sizes(ctx: &egui::Context, for_fingers: bool) {
    let height = CONTROL_HEIGHT[usize::from(for_fingers)];
    if (ctx.global_style().spacing.interact_size.y - height).abs() > f32::EPSILON {
        ctx.all_styles_mut(|style| {
            style.spacing.interact_size.y = height;
            style.spacing.slider_rail_height = if for_fingers { 12.0 } else { 8.0 };
        });
    }
}
