//! The six channels' bias and scale: what a real instrument adds to the paper's ideal
//! readings.
//!
//! Each fluxgate reads `F_i = s_i (K m)_i + b_i` and each accelerometer
//! `g_read,i = s_g,i g_i + b_g,i` (the body frame stays the accelerometers' frame, as the paper
//! defines it). Biases are fractions of |M| (fluxgates) and of |G| (accelerometers), so they
//! work with the model's unit fields; scales are pure factors, 1 when ideal.
//!
//! ```
//! use fluxgate_model::{ChannelKey, Channels};
//! use glam::DVec3;
//! let mut c = Channels::IDENTITY;
//! *c.get_mut(ChannelKey::BiasY) = 0.01;
//! *c.get_mut(ChannelKey::ScaleZ) = 1.002;
//! let ideal = DVec3::new(0.3, -0.4, 0.5);
//! let read = c.read_fluxgates(ideal);
//! assert_eq!(read, DVec3::new(0.3, -0.4 + 0.01, 0.5 * 1.002));
//! assert!(c.undo_fluxgates(read).abs_diff_eq(ideal, 1e-15));
//! ```

use core::fmt;
use core::str::FromStr;

use glam::DVec3;

/// The smallest scale factor a channel may have: below it the channel reads (almost)
/// nothing and its readings cannot be undone.
pub const MIN_SCALE: f64 = 1e-3;

/// The biases a sensor can have, as a fraction of |M| (a fluxgate's) or |G| (an
/// accelerometer's): what a layout file takes and the lab's sliders offer. A real one is
/// of the order of 1e-3; half the field is already no instrument.
pub const BIAS_RANGE: (f64, f64) = (-0.5, 0.5);

/// The scale factors a sensor can have (1 ideal; a real one is within 1e-2 of it): what a
/// layout file takes and the lab's sliders offer.
pub const SCALE_RANGE: (f64, f64) = (0.5, 2.0);

/// Bias and scale of the three fluxgates and the three accelerometers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Channels {
    /// `b_x, b_y, b_z`: added to each fluxgate reading, as a fraction of |M|.
    pub fluxgate_bias: DVec3,
    /// `s_x, s_y, s_z`: each fluxgate's scale factor (1 ideal).
    pub fluxgate_scale: DVec3,
    /// `b_g,x, b_g,y, b_g,z`: added to each accelerometer reading, as a fraction of |G|.
    pub gravity_bias: DVec3,
    /// `s_g,x, s_g,y, s_g,z`: each accelerometer's scale factor (1 ideal).
    pub gravity_scale: DVec3,
}

impl Default for Channels {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Channels {
    /// Ideal channels: no bias, unit scale (the paper's model).
    pub const IDENTITY: Self = Self {
        fluxgate_bias: DVec3::ZERO,
        fluxgate_scale: DVec3::ONE,
        gravity_bias: DVec3::ZERO,
        gravity_scale: DVec3::ONE,
    };

    /// Whether these are the ideal channels.
    #[must_use]
    pub fn is_identity(&self) -> bool {
        *self == Self::IDENTITY
    }

    /// The fluxgates' readings of the ideal projections `ideal = K m`. Ideal channels give
    /// back `ideal` bit for bit (a zero bias is not added: `−0 + 0` would be `+0`).
    #[must_use]
    pub fn read_fluxgates(&self, ideal: DVec3) -> DVec3 {
        read(ideal, self.fluxgate_scale, self.fluxgate_bias)
    }

    /// The ideal projections `K m` behind the fluxgate readings `read`.
    #[must_use]
    pub fn undo_fluxgates(&self, read: DVec3) -> DVec3 {
        (read - self.fluxgate_bias) / self.fluxgate_scale
    }

    /// The accelerometers' readings of gravity `g` in Rb (bit for bit `g` when ideal).
    #[must_use]
    pub fn read_gravity(&self, g: DVec3) -> DVec3 {
        read(g, self.gravity_scale, self.gravity_bias)
    }

    /// Gravity in Rb behind the accelerometer readings `read`.
    #[must_use]
    pub fn undo_gravity(&self, read: DVec3) -> DVec3 {
        (read - self.gravity_bias) / self.gravity_scale
    }

    /// The value stored under `key`.
    #[must_use]
    pub fn get(&self, key: ChannelKey) -> f64 {
        let (v, i) = self.slot(key);
        v[i]
    }

    /// The value stored under `key`, for writing.
    pub fn get_mut(&mut self, key: ChannelKey) -> &mut f64 {
        let i = key.axis();
        let v = match key.group() {
            0 => &mut self.fluxgate_bias,
            1 => &mut self.fluxgate_scale,
            2 => &mut self.gravity_bias,
            _ => &mut self.gravity_scale,
        };
        match i {
            0 => &mut v.x,
            1 => &mut v.y,
            _ => &mut v.z,
        }
    }

    fn slot(&self, key: ChannelKey) -> (DVec3, usize) {
        let v = match key.group() {
            0 => self.fluxgate_bias,
            1 => self.fluxgate_scale,
            2 => self.gravity_bias,
            _ => self.gravity_scale,
        };
        (v, key.axis())
    }

    /// The first value that cannot be used: a bias that is not finite, a scale that is not
    /// finite or is below [`MIN_SCALE`] (a channel that reads nothing, or reads backwards).
    #[must_use]
    pub fn first_unusable(&self) -> Option<(ChannelKey, f64)> {
        ChannelKey::ALL.into_iter().find_map(|key| {
            let v = self.get(key);
            let usable = v.is_finite() && (!key.is_scale() || v >= MIN_SCALE);
            (!usable).then_some((key, v))
        })
    }
}

fn read(ideal: DVec3, scale: DVec3, bias: DVec3) -> DVec3 {
    let scaled = scale * ideal;
    if bias == DVec3::ZERO {
        scaled
    } else {
        scaled + bias
    }
}

/// The names of the channels' biases and scales, as written in layout files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ChannelKey {
    /// `bias_x`: F_x's bias.
    BiasX,
    /// `bias_y`: F_y's bias.
    BiasY,
    /// `bias_z`: F_z's bias.
    BiasZ,
    /// `scale_x`: F_x's scale.
    ScaleX,
    /// `scale_y`: F_y's scale.
    ScaleY,
    /// `scale_z`: F_z's scale.
    ScaleZ,
    /// `gbias_x`: g_x's bias.
    GbiasX,
    /// `gbias_y`: g_y's bias.
    GbiasY,
    /// `gbias_z`: g_z's bias.
    GbiasZ,
    /// `gscale_x`: g_x's scale.
    GscaleX,
    /// `gscale_y`: g_y's scale.
    GscaleY,
    /// `gscale_z`: g_z's scale.
    GscaleZ,
}

impl ChannelKey {
    /// All twelve: the fluxgates' biases and scales, then the accelerometers'.
    pub const ALL: [Self; 12] = [
        Self::BiasX,
        Self::BiasY,
        Self::BiasZ,
        Self::ScaleX,
        Self::ScaleY,
        Self::ScaleZ,
        Self::GbiasX,
        Self::GbiasY,
        Self::GbiasZ,
        Self::GscaleX,
        Self::GscaleY,
        Self::GscaleZ,
    ];

    /// The key as written in files: `bias_x` … `gscale_z`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::BiasX => "bias_x",
            Self::BiasY => "bias_y",
            Self::BiasZ => "bias_z",
            Self::ScaleX => "scale_x",
            Self::ScaleY => "scale_y",
            Self::ScaleZ => "scale_z",
            Self::GbiasX => "gbias_x",
            Self::GbiasY => "gbias_y",
            Self::GbiasZ => "gbias_z",
            Self::GscaleX => "gscale_x",
            Self::GscaleY => "gscale_y",
            Self::GscaleZ => "gscale_z",
        }
    }

    /// The symbol the lab shows: `b_x`, `s_x` for the fluxgates' bias and scale, `b_gx`,
    /// `s_gx` for the accelerometers'.
    ///
    /// ```
    /// use fluxgate_model::ChannelKey;
    /// assert_eq!(ChannelKey::ScaleY.symbol(), "s_y");
    /// assert_eq!(ChannelKey::GbiasZ.symbol(), "b_gz");
    /// ```
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::BiasX => "b_x",
            Self::BiasY => "b_y",
            Self::BiasZ => "b_z",
            Self::ScaleX => "s_x",
            Self::ScaleY => "s_y",
            Self::ScaleZ => "s_z",
            Self::GbiasX => "b_gx",
            Self::GbiasY => "b_gy",
            Self::GbiasZ => "b_gz",
            Self::GscaleX => "s_gx",
            Self::GscaleY => "s_gy",
            Self::GscaleZ => "s_gz",
        }
    }

    /// Whether this is a scale (ideal value 1) rather than a bias (ideal 0).
    #[must_use]
    pub const fn is_scale(self) -> bool {
        matches!(self.group(), 1 | 3)
    }

    /// Whether this is one of the fluxgates' channels (not the accelerometers').
    #[must_use]
    pub const fn is_fluxgate(self) -> bool {
        self.group() < 2
    }

    /// The values a sensor's channel can have: [`SCALE_RANGE`] for a scale, [`BIAS_RANGE`]
    /// for a bias (the model itself computes with any usable value: see
    /// [`Channels::first_unusable`]).
    #[must_use]
    pub const fn sensor_range(self) -> (f64, f64) {
        if self.is_scale() {
            SCALE_RANGE
        } else {
            BIAS_RANGE
        }
    }

    /// Whether `value` is within [`ChannelKey::sensor_range`].
    #[must_use]
    pub fn in_sensor_range(self, value: f64) -> bool {
        let (low, high) = self.sensor_range();
        value >= low && value <= high
    }

    /// The ideal value: 0 for a bias, 1 for a scale.
    #[must_use]
    pub const fn ideal(self) -> f64 {
        if self.is_scale() { 1.0 } else { 0.0 }
    }

    /// 0: fluxgate bias, 1: fluxgate scale, 2: accelerometer bias, 3: accelerometer scale.
    const fn group(self) -> usize {
        (self as usize) / 3
    }

    /// The channel's axis: 0, 1, 2 for x, y, z.
    #[must_use]
    pub const fn axis(self) -> usize {
        (self as usize) % 3
    }
}

impl fmt::Display for ChannelKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A key that is not one of [`ChannelKey::ALL`]'s names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownChannelKey;

impl FromStr for ChannelKey {
    type Err = UnknownChannelKey;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or(UnknownChannelKey)
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // stored values come back exactly
mod tests {
    use super::*;

    #[test]
    fn every_key_has_its_own_slot_and_name() {
        let mut c = Channels::IDENTITY;
        for (i, key) in ChannelKey::ALL.into_iter().enumerate() {
            assert_eq!(c.get(key), key.ideal(), "{key}");
            #[allow(clippy::cast_precision_loss)]
            let v = 10.0 + i as f64;
            *c.get_mut(key) = v;
            assert_eq!(key.name().parse::<ChannelKey>(), Ok(key));
        }
        for (i, key) in ChannelKey::ALL.into_iter().enumerate() {
            #[allow(clippy::cast_precision_loss)]
            let v = 10.0 + i as f64;
            assert_eq!(c.get(key), v, "{key}");
        }
        assert_eq!(c.fluxgate_scale, DVec3::new(13.0, 14.0, 15.0));
        assert_eq!(c.gravity_bias, DVec3::new(16.0, 17.0, 18.0));
        assert!("gain".parse::<ChannelKey>().is_err());
    }

    #[test]
    fn reading_then_undoing_is_the_identity_and_bad_scales_are_named() {
        let mut c = Channels::IDENTITY;
        assert!(c.first_unusable().is_none());
        c.gravity_bias = DVec3::new(0.004, -0.002, 0.001);
        c.gravity_scale = DVec3::new(1.0005, 0.9995, 1.0);
        let g = DVec3::new(-0.6, 0.6, 0.5);
        assert!(c.undo_gravity(c.read_gravity(g)).abs_diff_eq(g, 1e-15));
        c.fluxgate_scale.y = 0.0;
        assert_eq!(c.first_unusable(), Some((ChannelKey::ScaleY, 0.0)));
        c.fluxgate_scale.y = 1.0;
        c.fluxgate_bias.z = f64::NAN;
        assert_eq!(c.first_unusable().map(|(k, _)| k), Some(ChannelKey::BiasZ));
    }
}
