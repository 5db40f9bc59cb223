//! The map while it catches up with a dragged slider (issue 18).

pub const ENTRIES: &[(&str, &str)] = &[(
    "Catching up with the sliders: the map shown is of an earlier setting (φ {}°, ν {}°; \
     {}° cells)",
    "Догоняю ползунки: показана карта прежней настройки (φ {}°, ν {}°; ячейки {}°)",
)];
