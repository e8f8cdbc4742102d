#pragma once
// Resampling a capture to an animation frame rate (24, 30, 60 fps) without aliasing.
#include <papilio/core/capture.hpp>

namespace papilio::report {

// Low-pass cutoff used before resampling to fps: 0.4 x fps (80 % of the new Nyquist frequency).
inline double anti_alias_cutoff_hz(double fps) { return 0.4 * fps; }

// Zero-phase low-pass of one series in place: a 2nd-order Butterworth section run forward and
// backward (4th-order magnitude, -6 dB at cutoff_hz, no phase shift), the ends padded by odd
// reflection. The series must have no NaN. Cutoffs at or above rate_hz / 2 leave it unchanged.
void lowpass_zero_phase(std::span<double> series, double rate_hz, double cutoff_hz);

// Returns the capture at fps frames per second: every marker with at least one sample has its
// gaps bridged linearly, is low-passed at anti_alias_cutoff_hz(fps) when fps is below the capture
// rate, then interpolated linearly at t_k = k / fps for t_k <= (n_frames - 1) / rate_hz. The fill
// record of an output sample is that of the nearest input frame; markers without any sample stay
// missing. Fails (usage) for fps not finite or <= 0, (bad_data) for a capture of < 2 frames.
Expected<Capture> resample(const Capture& capture, double fps);

}  // namespace papilio::report
