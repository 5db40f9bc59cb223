//! The Earth's normal gravity on WGS 84: Somigliana's closed formula on the ellipsoid and the
//! second-order height correction above it (NIMA TR8350.2, 3rd edition, eqs. 4-1 and 4-3).
//! The reference a survey's measured total gravity is checked against.

/// WGS 84's normal gravity at the equator, m/s² (γ_e).
pub const GAMMA_EQUATOR: f64 = 9.780_325_335_9;
/// Somigliana's constant k = (b γ_p) / (a γ_e) − 1.
const SOMIGLIANA_K: f64 = 0.001_931_852_652_41;
/// The first eccentricity squared, e².
const E2: f64 = 0.006_694_379_990_14;
/// The semi-major axis a, m.
const A: f64 = 6_378_137.0;
/// The flattening f.
const F: f64 = 1.0 / 298.257_223_563;
/// m = ω² a² b / GM.
const M: f64 = 0.003_449_786_506_84;

/// Normal gravity, m/s², at geodetic `latitude_deg` and `altitude_km` above the ellipsoid:
/// `γ = γ_e (1 + k sin²φ) / √(1 − e² sin²φ)` (eq. 4-1), then
/// `γ_h = γ [1 − 2/a (1 + f + m − 2 f sin²φ) h + 3 h² / a²]` (eq. 4-3).
///
/// ```
/// use fluxgate_review::gravity::normal_gravity;
/// assert!((normal_gravity(0.0, 0.0) - 9.780_325_3).abs() < 1e-7);
/// assert!((normal_gravity(45.0, 0.0) - 9.806_197_8).abs() < 1e-7);
/// assert!((normal_gravity(90.0, 0.0) - 9.832_184_9).abs() < 1e-7);
/// assert!(normal_gravity(45.0, 1.0) < normal_gravity(45.0, 0.0) - 3e-3); // ≈ 3.1 mGal per 10 m
/// ```
#[must_use]
pub fn normal_gravity(latitude_deg: f64, altitude_km: f64) -> f64 {
    let s2 = libm::sin(latitude_deg.to_radians()).powi(2);
    let on_ellipsoid = GAMMA_EQUATOR * (1.0 + SOMIGLIANA_K * s2) / libm::sqrt(1.0 - E2 * s2);
    let h = altitude_km * 1e3;
    on_ellipsoid * (1.0 - 2.0 / A * (1.0 + F + M - 2.0 * F * s2) * h + 3.0 * h * h / (A * A))
}

#[cfg(test)]
mod tests {
    use super::normal_gravity;

    /// The published values (TR8350.2 table 3.4 and the issue's): the equator, 45° and the
    /// poles at sea level, to the seventh decimal; south as north.
    #[test]
    fn published_values_at_sea_level() {
        for (lat, gamma) in [
            (0.0, 9.780_325_3),
            (45.0, 9.806_197_8),
            (90.0, 9.832_184_9),
            (-90.0, 9.832_184_9),
        ] {
            assert!(
                (normal_gravity(lat, 0.0) - gamma).abs() < 5e-8,
                "{lat}: {}",
                normal_gravity(lat, 0.0)
            );
        }
    }

    /// The height correction against the free-air gradient: about −0.3086 mGal/m at 45°, and
    /// the second-order term's share at 10 km (3 h²/a² γ ≈ 7.2e-5 m/s²).
    #[test]
    fn the_height_correction_is_the_free_air_gradient_and_its_second_order() {
        let g0 = normal_gravity(45.0, 0.0);
        let per_metre = (normal_gravity(45.0, 0.001) - g0) / 1.0;
        assert!((per_metre + 3.086e-6).abs() < 2e-9, "{per_metre}");
        let h: f64 = 10_000.0;
        let first_order = normal_gravity(45.0, 10.0) - 3.0 * h * h / 6_378_137f64.powi(2) * g0;
        let linear = g0 + per_metre * h;
        assert!(
            (first_order - linear).abs() < 1e-7,
            "{first_order} {linear}"
        );
    }
}
