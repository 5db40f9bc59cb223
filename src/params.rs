//! [`Params`]: every input of the lab — the angles in degrees, the channels' biases and scales
//! — the whole UI state that matters, plain data, with the address-bar encoding
//! `alpha=..&theta=..&…`.

use fluxgate_model::{ChannelKey, Channels, Field, Layout, LayoutKey, Orientation};
use fluxgate_review::layout_file::LayoutValues;

pub use crate::param_table::{Group, Param, Range, Upper};

/// Every input angle, in degrees, as shown on the sliders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// α, degrees.
    pub alpha: f64,
    /// θ, degrees.
    pub theta: f64,
    /// φ, degrees.
    pub phi: f64,
    /// ν, degrees.
    pub dip: f64,
    /// The layout as built: what the readings come from.
    pub built: LayoutValues,
    /// The layout the instrument's algorithm uses; `None`: the same as built.
    pub believed: Option<LayoutValues>,
}

impl Default for Params {
    /// A tilted sensor with small build errors, in a mid-latitude field: every method
    /// gives a different answer from the first frame.
    fn default() -> Self {
        Self {
            alpha: 30.0,
            theta: 60.0,
            phi: 45.0,
            dip: 70.0,
            // β1, β2, Δβ1, Δβ2, δx, δy, λ, ε.
            built: LayoutValues::angles([35.0, 35.0, 1.0, -0.5, 0.5, -0.3, 0.2, 0.4]),
            believed: None,
        }
    }
}

/// A problem with one `key=value` pair of an address or a `set()` call (shown, in English, by
/// [`crate::address`], which knows every key).
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// The key is not one of the twelve.
    UnknownKey(String),
    /// The value is not a finite number.
    NotANumber {
        /// The parameter.
        param: Param,
        /// What was given.
        value: String,
    },
    /// The value lies outside the parameter's range.
    OutOfRange {
        /// The parameter.
        param: Param,
        /// What was given.
        value: f64,
    },
    /// A setting of the lab (not an angle) with a value it does not take.
    BadSetting {
        /// The key (`theme`, `lecture`, `analysis`, …).
        key: String,
        /// What was given.
        value: String,
        /// What it takes.
        expected: &'static str,
    },
}

impl Params {
    /// The value of `param`, degrees.
    #[must_use]
    pub fn get(&self, param: Param) -> f64 {
        let believed = self.believed.as_ref().unwrap_or(&self.built);
        match param {
            Param::Alpha => self.alpha,
            Param::Theta => self.theta,
            Param::Phi => self.phi,
            Param::Dip => self.dip,
            Param::Layout(k) => self.built.get(k),
            Param::Believed(k) => believed.get(k),
            Param::Channel(k) => self.built.channel(k),
            Param::BelievedChannel(k) => believed.channel(k),
        }
    }

    /// The value of `param`, degrees, for writing. Writing a believed angle while the
    /// instrument believes the build starts its own layout from the built one.
    pub fn get_mut(&mut self, param: Param) -> &mut f64 {
        match param {
            Param::Alpha => &mut self.alpha,
            Param::Theta => &mut self.theta,
            Param::Phi => &mut self.phi,
            Param::Dip => &mut self.dip,
            Param::Layout(k) => self.built.get_mut(k),
            Param::Believed(k) => self.believed.get_or_insert(self.built).get_mut(k),
            Param::Channel(k) => self.built.channel_mut(k),
            Param::BelievedChannel(k) => self.believed.get_or_insert(self.built).channel_mut(k),
        }
    }

    /// Sets every parameter of `group` back to its default (for [`Group::Believed`]: back
    /// to believing the build; for the channels: ideal).
    pub fn reset_group(&mut self, group: Group) {
        match group {
            Group::Believed => {
                self.believed = None;
                return;
            }
            Group::Channels => {
                self.built.channels = Channels::IDENTITY;
                return;
            }
            Group::BelievedChannels => {
                if let Some(believed) = &mut self.believed {
                    believed.channels = Channels::IDENTITY;
                }
                return;
            }
            _ => {}
        }
        let defaults = Self::default();
        for p in group.params() {
            *self.get_mut(p) = defaults.get(p);
        }
    }

    /// Brings directions edited past a full turn back into `[0, 360)` (a slider can reach
    /// 360 itself). Other values are left exactly as they are.
    pub fn wrap_directions(&mut self) {
        for p in [Param::Alpha, Param::Phi] {
            let v = self.get_mut(p);
            if v.is_finite() && !Param::Alpha.range().contains(*v) {
                *v = v.rem_euclid(360.0);
            }
        }
    }

    /// Sets `param` to `value` if it is allowed; the value is stored exactly as given.
    ///
    /// # Errors
    /// [`ParamError::NotANumber`] for NaN or infinity, [`ParamError::OutOfRange`].
    pub fn set(&mut self, param: Param, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotANumber {
                param,
                value: value.to_string(),
            });
        }
        if !param.range().contains(value) {
            return Err(ParamError::OutOfRange { param, value });
        }
        *self.get_mut(param) = value;
        Ok(())
    }

    /// Sets every angle and channel term of the built layout, or (`believed`) of the believed
    /// one, to `inputs`, each checked against its slider's range; on a problem nothing changes.
    ///
    /// # Errors
    /// The first value outside its range (or not finite).
    pub fn set_layout(&mut self, believed: bool, inputs: &LayoutValues) -> Result<(), ParamError> {
        let mut next = *self;
        for key in LayoutKey::ALL {
            let param = if believed {
                Param::Believed(key)
            } else {
                Param::Layout(key)
            };
            next.set(param, inputs.get(key))?;
        }
        for key in ChannelKey::ALL {
            let param = if believed {
                Param::BelievedChannel(key)
            } else {
                Param::Channel(key)
            };
            next.set(param, inputs.channel(key))?;
        }
        *self = next;
        Ok(())
    }

    /// Applies an address such as `#alpha=30&theta=60`: every good pair is applied, every
    /// bad one is reported (missing keys keep their values). A leading `#` is optional;
    /// empty pieces are ignored.
    pub fn apply_query(&mut self, query: &str) -> Vec<ParamError> {
        let query = query.strip_prefix('#').unwrap_or(query);
        let mut errors = Vec::new();
        for pair in query.split('&').filter(|p| !p.is_empty()) {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            let Some(param) = Param::from_key(key) else {
                errors.push(ParamError::UnknownKey(key.to_owned()));
                continue;
            };
            let result = value
                .trim()
                .parse::<f64>()
                .map_err(|_| ParamError::NotANumber {
                    param,
                    value: value.to_owned(),
                })
                .and_then(|v| self.set(param, v));
            if let Err(e) = result {
                errors.push(e);
            }
        }
        errors
    }

    /// The address encoding of every parameter, `alpha=30&theta=60&…`, each number in its
    /// shortest form that reads back exactly. Every angle is written; a channel term only
    /// where it is not ideal, so links without them (ideal channels) stay as they were.
    #[must_use]
    pub fn to_query(&self) -> String {
        let believed: &[Param] = if self.believed.is_some() {
            &Param::BELIEVED
        } else {
            &[]
        };
        let channels = !self.built.ideal_channels();
        let believed_channels = self.believed.is_some_and(|b| !b.ideal_channels());
        Param::ALL
            .iter()
            .chain(believed)
            .chain(Param::CHANNELS.iter().filter(|_| channels))
            .chain(
                Param::BELIEVED_CHANNELS
                    .iter()
                    .filter(|_| believed_channels),
            )
            .map(|&p| format!("{}={}", p.key(), self.get(p)))
            .collect::<Vec<_>>()
            .join("&")
    }

    /// The tool's orientation.
    #[must_use]
    pub fn orientation(&self) -> Orientation {
        Orientation::from_degrees(self.alpha, self.theta, self.phi)
    }

    /// The local field.
    #[must_use]
    pub fn field(&self) -> Field {
        Field::from_dip_degrees(self.dip)
    }

    /// The fluxgates' layout as built (what the readings come from).
    #[must_use]
    pub fn layout(&self) -> Layout {
        self.built.layout()
    }

    /// The layout the instrument believes (the built one unless set apart).
    #[must_use]
    pub fn believed_layout(&self) -> Layout {
        self.believed.unwrap_or(self.built).layout()
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // values must come back exactly, not approximately
mod tests {
    use fluxgate_model::Angle;

    use super::*;

    #[test]
    fn query_round_trips_exactly() {
        let mut p = Params {
            alpha: 123.456_789_012_345,
            ..Params::default()
        };
        *p.built.get_mut(LayoutKey::Dbeta1) = -0.1 - 0.2;
        *p.built.get_mut(LayoutKey::Epsilon) = 1.0 / 3.0;
        let mut q = Params {
            alpha: 0.0,
            ..Params::default()
        };
        assert!(q.apply_query(&format!("#{}", p.to_query())).is_empty());
        assert_eq!(p, q);
    }

    #[test]
    fn channel_terms_round_trip_and_a_believed_layout_keeps_its_own() {
        use fluxgate_model::ChannelKey;
        // Built channels apart from ideal, the believed ones ideal: the address writes the
        // built ones only, after the believed angles, so reading it back (onto the defaults)
        // gives the believed layout its own ideal channels again.
        let mut p = Params::default();
        p.set(Param::Believed(LayoutKey::Dbeta1), 0.0).unwrap();
        p.set(Param::Channel(ChannelKey::BiasX), 0.004).unwrap();
        p.set(Param::Channel(ChannelKey::GscaleZ), 0.999).unwrap();
        assert!(p.believed.unwrap().ideal_channels());
        let query = p.to_query();
        assert!(
            query.contains("&bias_x=0.004&") && !query.contains("cal_bias_x"),
            "{query}"
        );
        let mut q = Params::default();
        assert!(q.apply_query(&query).is_empty());
        assert_eq!(p, q);
        // Both apart: every believed channel key is written too.
        p.set(Param::BelievedChannel(ChannelKey::ScaleY), 1.0016)
            .unwrap();
        let mut q = Params::default();
        assert!(q.apply_query(&p.to_query()).is_empty());
        assert_eq!(p, q);
        assert_eq!(q.believed_layout().channels.fluxgate_scale.y, 1.0016);
        assert_eq!(q.layout().channels.gravity_scale.z, 0.999);
        // Out of range, and not a number: named in the channel's own terms.
        let e = p.set(Param::Channel(ChannelKey::ScaleX), 2.5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "`scale_x` = 2.5 is outside its range [0.5, 2]"
        );
        let e = p.apply_query("cal_bias_z=big");
        assert_eq!(e[0].to_string(), "`cal_bias_z`: `big` is not a number");
        // A huge value as 1e308, not its 309 digits, in both languages.
        let e = p
            .set(Param::Channel(ChannelKey::ScaleX), 1e308)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "`scale_x` = 1e308 is outside its range [0.5, 2]"
        );
        assert!(crate::messages::param_error(crate::i18n::Lang::Ru, &e).contains("= 1e308 вне"));
        // Resetting the channel groups: ideal again, the angles untouched.
        p.reset_group(Group::Channels);
        p.reset_group(Group::BelievedChannels);
        assert!(p.built.ideal_channels() && p.believed.unwrap().ideal_channels());
        assert_eq!(p.believed.unwrap().get(LayoutKey::Dbeta1), 0.0);
    }

    #[test]
    fn bad_pairs_are_named_and_the_rest_applied() {
        let mut p = Params::default();
        let errors = p.apply_query("alpha=10&bogus=1&theta=abc&dip=95&phi=359.5");
        assert_eq!(p.alpha, 10.0);
        assert_eq!(p.phi, 359.5);
        assert_eq!(p.theta, Params::default().theta);
        assert_eq!(p.dip, Params::default().dip);
        let text: Vec<String> = errors.iter().map(ToString::to_string).collect();
        assert_eq!(text.len(), 3, "{text:?}");
        assert!(text[0].contains("bogus"));
        assert!(text[1].contains("theta"));
        assert!(text[2].contains("dip"));
    }

    #[test]
    fn a_full_turn_is_out_of_range_but_zero_is_not() {
        let mut p = Params::default();
        assert!(p.set(Param::Alpha, 360.0).is_err());
        assert!(p.set(Param::Alpha, 0.0).is_ok());
        assert!(p.set(Param::Theta, 180.0).is_ok());
        assert!(p.set(Param::Theta, f64::NAN).is_err());
    }

    #[test]
    fn layout_keys_map_to_the_model() {
        let p = Params::default();
        let layout = p.layout();
        for key in LayoutKey::ALL {
            assert!((layout.get(key).degrees() - p.get(Param::Layout(key))).abs() < 1e-12);
            assert_eq!(
                LayoutKey::ALL[key as usize],
                key,
                "the table's order is the model's"
            );
        }
        assert_eq!(LayoutValues::of(&layout), p.built);
    }

    #[test]
    fn the_believed_layout_is_the_build_until_set_apart() {
        let mut p = Params::default();
        assert_eq!(p.believed_layout(), p.layout());
        assert_eq!(p.get(Param::Believed(LayoutKey::Dbeta1)), 1.0);
        assert!(!p.to_query().contains("cal_"));
        // Setting one believed angle starts the believed layout from the build.
        p.set(Param::Believed(LayoutKey::Dbeta1), 0.0).unwrap();
        assert_eq!(p.believed.unwrap().get(LayoutKey::Beta1), 35.0);
        assert_eq!(p.believed_layout().dbeta1, Angle::ZERO);
        assert_eq!(
            p.layout().dbeta1,
            Angle::from_degrees(1.0),
            "the build is untouched"
        );
        let query = p.to_query();
        assert!(
            query.contains("&cal_dbeta1=0&") && query.ends_with("cal_epsilon=0.4"),
            "{query}"
        );
        // The address round-trips it, and an old link (no cal_ keys) believes the build.
        let mut q = Params::default();
        assert!(q.apply_query(&query).is_empty());
        assert_eq!(p, q);
        let mut old = Params::default();
        assert!(old.apply_query("alpha=10&beta1=20").is_empty());
        assert!(old.believed.is_none());
        p.reset_group(Group::Believed);
        assert!(p.believed.is_none());
    }
}
