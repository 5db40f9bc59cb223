//! Summary statistics of a sample of signed errors.

/// Mean, spread and percentiles of the absolute value of a sample of errors (degrees).
///
/// `std` is the population standard deviation (divisor n), so that `rms² = mean² + std²`.
/// Percentiles interpolate linearly between order statistics (position `p·(n − 1)` in the
/// sorted sample, as numpy's default).
///
/// ```
/// use fluxgate_review::Stats;
/// let stats = Stats::of(&[1.0, -1.0, 3.0, -3.0]).unwrap();
/// assert_eq!((stats.mean, stats.rms, stats.max_abs), (0.0, 5.0_f64.sqrt(), 3.0));
/// assert_eq!(stats.p50_abs, 2.0); // between the sorted |e| 1, 1, 3, 3
/// assert!(Stats::of(&[]).is_none());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stats {
    /// Mean of the signed errors.
    pub mean: f64,
    /// Population standard deviation of the signed errors.
    pub std: f64,
    /// Root mean square of the signed errors.
    pub rms: f64,
    /// Median of |error|.
    pub p50_abs: f64,
    /// 95th percentile of |error|.
    pub p95_abs: f64,
    /// 99th percentile of |error|.
    pub p99_abs: f64,
    /// Largest |error|.
    pub max_abs: f64,
}

impl Stats {
    /// The statistics of `errors`, or `None` for an empty sample.
    #[must_use]
    pub fn of(errors: &[f64]) -> Option<Self> {
        if errors.is_empty() {
            return None;
        }
        let n = errors.len() as f64;
        let mean = errors.iter().sum::<f64>() / n;
        let variance = errors.iter().map(|e| (e - mean) * (e - mean)).sum::<f64>() / n;
        let mean_square = errors.iter().map(|e| e * e).sum::<f64>() / n;
        let mut magnitudes: Vec<f64> = errors.iter().map(|e| e.abs()).collect();
        magnitudes.sort_unstable_by(f64::total_cmp);
        Some(Self {
            mean,
            std: libm::sqrt(variance),
            rms: libm::sqrt(mean_square),
            p50_abs: percentile(&magnitudes, 0.50),
            p95_abs: percentile(&magnitudes, 0.95),
            p99_abs: percentile(&magnitudes, 0.99),
            max_abs: magnitudes[magnitudes.len() - 1],
        })
    }
}

/// The `p`-quantile of the sorted, non-empty `sorted`, by linear interpolation.
fn percentile(sorted: &[f64], p: f64) -> f64 {
    let position = p * (sorted.len() - 1) as f64;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // 0 ≤ position < len
    let below = libm::floor(position) as usize;
    let above = (below + 1).min(sorted.len() - 1);
    let fraction = position - below as f64;
    sorted[below] + fraction * (sorted[above] - sorted[below])
}
