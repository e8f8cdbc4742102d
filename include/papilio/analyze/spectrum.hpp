#pragma once
// Amplitude spectra and peak frequencies of evenly sampled series (paper Section 6, Figure 11).
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace papilio::analyze {

// One-sided amplitude spectrum of a mean-removed series, no window, no zero padding (the
// paper-compatible spectrum of Table 2). Bin k is at k * rate_hz / n_samples; amplitude is in the
// series' unit, scaled so a sine of amplitude A gives A at its bin (2|X_k|/N; |X_k|/N at 0 and
// at the Nyquist bin). Precondition: no NaN in the series (callers pass a gap-free run).
struct Spectrum {
  double rate_hz = 0.0;
  std::size_t n_samples = 0;
  std::vector<double> frequency_hz;
  std::vector<double> amplitude;
  double bin_hz() const { return n_samples > 0 ? rate_hz / double(n_samples) : 0.0; }
};
Spectrum amplitude_spectrum(std::span<const double> series, double rate_hz);

// The largest bin strictly above min_hz (the raw bin, as the paper reports it); none when the
// spectrum has no bin above min_hz.
struct Peak {
  std::size_t bin = 0;
  double frequency_hz = 0.0;
  double amplitude = 0.0;
};
std::optional<Peak> find_peak(const Spectrum& spectrum, double min_hz);

// Least-squares fit of a sine and its harmonics at one fundamental frequency f on a polynomial
// baseline of degree `trend_degree` (0 = a constant):
//   x(t) ~ sum_{d=0..D} c_d u^d + sum_{h=1..n_harmonics} a_h cos(2 pi h f t) + b_h sin(2 pi h f t),
// u = the sample index mapped to [-1, 1]. Amplitude and phase are those of the fundamental.
// Fitting the trend jointly keeps a polynomial from absorbing part of the oscillation.
struct SineFit {
  double frequency_hz = 0.0;
  double amplitude = 0.0;   // sqrt(a^2 + b^2), in the series' unit
  double phase_rad = 0.0;   // x ~ c + amplitude * cos(2 pi f t - phase_rad), t = index / rate
  double offset = 0.0;      // c_0
  std::vector<double> baseline;  // c_0 + c_1 u + ... at every sample
  double explained = 0.0;   // sum of squares explained by the sine (the objective maximised)
};
SineFit fit_sine(std::span<const double> series, double rate_hz, double frequency_hz,
                 int n_harmonics = 1, int trend_degree = 0);

// Sub-bin frequency of a peak: the fundamental within one bin of the raw peak that maximises the
// explained variance of fit_sine with `n_harmonics` (a fine grid, then golden-section search).
// For a sine in white noise and n_harmonics = 1 this is the maximum-likelihood estimate; the
// harmonics keep a non-sinusoidal stroke (beta, pitch) from pulling the estimate. Its error does
// not depend on where f falls between bins. Precondition: as amplitude_spectrum.
SineFit refine_peak(std::span<const double> series, double rate_hz, const Peak& peak,
                    int n_harmonics = 2, int trend_degree = 0);

}  // namespace papilio::analyze
