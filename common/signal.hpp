#pragma once
/// Signal processing of sampled time series: Savitzky-Golay smoothing and the metrics of one
/// pressure pulse (thesis 5.5.2: the contact pressure "filtered using the Savitzky-Golay
/// filtration method", its peak, amplitude and pulse duration, Fig 5.6).
#include <optional>
#include <span>
#include <vector>

namespace urosim {

/// Savitzky-Golay smoothing (Savitzky & Golay 1964) of uniformly sampled data: each output value
/// is the least-squares polynomial of degree `order` over the `window` samples centred on it,
/// evaluated there. The first and last (window - 1)/2 values come from the polynomial fitted to
/// the first (last) full window, evaluated at their own positions, so a polynomial of degree <=
/// order is reproduced exactly everywhere. A series shorter than `window` is smoothed with the
/// largest odd window it holds and an order of at most that window - 1.
/// @pre window odd and >= 1, 0 <= order < window
/// @throws std::invalid_argument otherwise
std::vector<double> savitzky_golay(std::span<const double> y, int window, int order);

/// The odd sample count nearest to `window_s / sample_interval_s`, at least order + 1 (rounded
/// up to odd): a smoothing window given in time, for savitzky_golay.
int savitzky_golay_samples(double window_s, double sample_interval_s, int order);

/// The metrics of one pulse above a resting level (Fig 5.6).
struct PulseMetrics {
  bool valid = false;             ///< false for fewer than 3 samples or a flat series
  double peak = 0;                ///< largest value (units of p)
  double peak_time = 0;           ///< s
  double resting = 0;             ///< the resting level used (given, or estimated)
  double amplitude = 0;           ///< peak - resting
  double threshold = 0;           ///< resting + threshold_fraction x amplitude
  double pulse_start = 0;         ///< s, where p rises through threshold before the peak
  double pulse_end = 0;           ///< s, where p falls through threshold after the peak
  double pulse_duration_s = 0;    ///< pulse_end - pulse_start
  double pulse_half_width_s = 0;  ///< width at resting + amplitude / 2
  bool complete = false;  ///< both threshold crossings lie inside the series (else clipped at
                          ///< its ends)
};

/// Peak, amplitude and widths of the pulse around the largest value of p(t).
///
/// - resting: the given level, or else the baseline estimated as the smaller of the medians of
///   the first and of the last 10% of the samples (the smaller, so that a run ending before the
///   pressure has returned still finds the level it started from).
/// - pulse_duration_s (thesis L.1817, "the time when the contact pressure increases to its
///   maximum value and then gradually drops"): the full width of the pulse above the resting
///   level, from where p leaves it to where it returns around the peak. As the thesis's curves
///   start and end at the resting level itself (0 contact pressure), "above" means above
///   threshold = resting + threshold_fraction x amplitude (default 2%), so noise at rest does not
///   stretch the width. Crossing times are interpolated linearly between samples; a crossing
///   outside the series is clipped to its end (complete = false).
/// - pulse_half_width_s: the same at resting + amplitude / 2 (full width at half maximum).
/// @pre t increasing, t.size() == p.size()
PulseMetrics pulse_metrics(std::span<const double> t, std::span<const double> p,
                           std::optional<double> resting = std::nullopt,
                           double threshold_fraction = 0.02);

/// The median (mean of the middle two for an even count); 0 for an empty span.
double median(std::span<const double> values);

}  // namespace urosim
