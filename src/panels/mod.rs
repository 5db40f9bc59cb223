//! One module per panel, each a `ui` function over the app's plain state. Where a panel is
//! placed is [`crate::layout`]'s business, not theirs.

pub mod controls;
pub mod help;
pub mod readouts;
pub mod toolbar;
pub mod view;
