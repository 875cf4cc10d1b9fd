// Per-sweep preprocessing: raw C x D traces -> C x D' model input columns.
//
// Every path that turns sweeps into model input (map builder, localizer, training export,
// evaluation) goes through this one implementation, so a map entry and a live query of
// the same ground are computed identically. The physics each step corrects:
//
//  1. DC removal      - the receiver's offset (e.g. 16-bit offset binary, ADC bias) is a
//                       constant per trace; subtract the trace mean.
//  2. Dewow           - the "wow": a slowly decaying low-frequency swell caused by
//                       inductive coupling and receiver saturation after the direct wave.
//                       A centred running mean over `dewow_window_ns` is subtracted
//                       (a high-pass with cut-off ~ 1 / window).
//  3. Time zero       - cable length, temperature drift and antenna height move the
//                       instant the pulse leaves the antenna within the record. Either a
//                       fixed time zero from the unit's calibration, or the first break:
//                       the first sample whose |amplitude| reaches a fraction of the
//                       trace maximum, minus an offset that keeps the wavelet onset.
//                       `first_break` picks per channel (cable delays differ);
//                       `first_break_common` uses the median pick of all channels,
//                       robust to a channel whose pick an interference spike corrupted.
//  4. Crop + resample - keep [crop_start_ns, crop_end_ns) after time zero (the depth
//                       range that holds ground, not air or noise floor) and average it
//                       into `depth_bins` equal bins (area resampling: anti-aliased when
//                       shrinking, so D' no longer depends on the unit's sampling rate).
//                       Time beyond the end of the record reads as 0.
//  5. Depth gain      - echoes from depth are weaker by geometric spreading (~1/r for a
//                       point target) and by attenuation (exp(-alpha r)). Each bin is
//                       multiplied by g(t) = (1 + a t) * 10^(b t / 20), capped at
//                       gain_max, with t the bin-centre time after time zero, a =
//                       gain_linear_per_ns and b = gain_exp_db_per_ns.
//  5b. AGC           - automatic gain control (GPRPy agcGain, RGPR gain "agc"): each bin
//                       times the trace's RMS over the RMS of the trace in a centred
//                       window of `agc_window_ns` around it, at most `agc_max_gain`. A
//                       fixed depth gain suits one antenna and soil (100x lifts a 300 MHz
//                       beach line and buries a 100 MHz one in noise); the envelope's own
//                       level adapts to either, and the cap keeps a noise floor from being
//                       lifted to the echoes' level. 0 = off.
//  6. Background      - the "mean trace": what every trace of a line holds whatever the
//     removal           ground below is (antenna ringing, the direct air/ground wave,
//                       reflections off the vehicle, horizontal layers), usually far
//                       stronger than the sparse scatterers that tell one place from
//                       another; left in, it dominates every correlation, so all windows
//                       look alike. The standard step (GPRPy remMeanTrace, RGPR
//                       backgroundRemoval, readgssi bgr) subtracts the mean of a sliding
//                       window of traces. Online only past traces exist, so here it is
//                       causal: each column minus the mean of the last
//                       `background_window` columns of the pipeline (this one included;
//                       fewer after a reset), per channel and depth bin. It acts on the
//                       columns (distance-resampled in distance mode), so the window spans
//                       background_window x window_spacing_m metres whatever the speed,
//                       and a stopped vehicle adds no columns and so cannot erase its own
//                       ground. 0 = off. A flat layer survives only if it varies within
//                       the window; a point scatterer's hyperbola, narrower than the
//                       window, survives.
//  7. Normalisation   - per window, not per sweep (see RollingWindow): z-score over the
//                       whole C x D' x L window removes the overall amplitude change that
//                       soil moisture and antenna height cause.
//
// Steps 1-5b are per sweep (Preprocessor); step 6 needs the columns before it
// (BackgroundRemover, run by ScanPipeline on each column it adds); step 7 is the window's.
#pragma once

#include <string>
#include <vector>

#include "edenet_localization/core/sweep.hpp"

namespace edenet {

enum class TimeZeroMode { kFixed, kFirstBreak, kFirstBreakCommon };
enum class Normalization { kNone, kZScore };

const char* timeZeroModeName(TimeZeroMode mode);
/// Parses "fixed" | "first_break" | "first_break_common"; false if unknown.
bool parseTimeZeroMode(const std::string& text, TimeZeroMode* mode);
const char* normalizationName(Normalization mode);
/// Parses "none" | "zscore"; false if unknown.
bool parseNormalization(const std::string& text, Normalization* mode);

/// Preprocessing parameters. Names match the yaml keys (config/*.yaml).
struct PreprocessConfig {
  bool remove_dc = true;
  double dewow_window_ns = 5.0;  ///< 0 disables dewow
  TimeZeroMode time_zero_mode = TimeZeroMode::kFirstBreakCommon;
  double time_zero_ns = 0.0;            ///< kFixed: time zero in the unit's time base
  double first_break_threshold = 0.5;   ///< (0, 1]: fraction of the trace's max |a|
  double first_break_offset_ns = 1.0;   ///< time zero = first break - offset
  double crop_start_ns = 0.0;           ///< after time zero, >= 0
  double crop_end_ns = 32.0;            ///< after time zero, > crop_start_ns
  int depth_bins = 64;                  ///< D'
  double gain_linear_per_ns = 0.1;      ///< a >= 0
  double gain_exp_db_per_ns = 0.3;      ///< b >= 0
  double gain_max = 100.0;              ///< >= 1
  double agc_window_ns = 0.0;           ///< AGC envelope window; 0 = off
  double agc_max_gain = 10.0;           ///< AGC: cap on the gain over the trace's level, >= 1
  int background_window = 0;            ///< columns in the causal mean trace; 0 = off
  Normalization normalization = Normalization::kZScore;

  /// Width of one output depth bin in ns (the crop divided into depth_bins).
  double binNs() const { return (crop_end_ns - crop_start_ns) / depth_bins; }
  /// Empty when valid, otherwise "name = value: what is allowed".
  std::string validate() const;
  /// Canonical "key=value;..." text: identical configs give identical strings. Used in
  /// the fingerprints that tie weights and maps to the preprocessing they were made with.
  std::string canonical() const;
};

/// The keys two canonical texts disagree on, "key: A in <a_name>, B <b_name>; ..." (a key
/// one text lacks, such as the AGC's when off, reads "off"); empty when they agree. For
/// refusals a user can act on without comparing two long strings by eye.
std::string canonicalDifferences(const std::string& a, const std::string& b, const std::string& a_name,
                                 const std::string& b_name);

/// Applies PreprocessConfig to sweeps. Holds scratch buffers: one instance per thread.
class Preprocessor {
 public:
  /// Throws std::invalid_argument with PreprocessConfig::validate()'s message.
  explicit Preprocessor(const PreprocessConfig& config);

  const PreprocessConfig& config() const { return config_; }
  int depthBins() const { return config_.depth_bins; }

  /// Writes sweep.channels * depth_bins floats, channel-major, into `out`.
  /// The sweep must have passed validateSweep(). Returns the time zero (ns in the unit's
  /// time base) used for each channel in `time_zero_ns` if non-null.
  void apply(const Sweep& sweep, float* out, std::vector<double>* time_zero_ns = nullptr);

  /// Gain at time t (ns after time zero): exposed for tests and documentation plots.
  double gainAt(double t_ns) const;

 private:
  double pickFirstBreak(const float* trace, int samples, double dt_ns) const;
  void resampleTrace(const float* trace, int samples, double dt_ns, double t0_ns,
                     float* out) const;
  void applyAgc(float* bins);

  int agc_half_bins_ = -1;         // AGC half window in output bins; -1 = off
  std::vector<double> agc_prefix_; // scratch: prefix sums of squares for the AGC

  PreprocessConfig config_;
  std::vector<float> gain_table_;  // per output bin
  std::vector<float> trace_;       // scratch: one conditioned trace
  std::vector<float> traces_;      // scratch: all conditioned traces (C x D)
  std::vector<double> prefix_;     // scratch: prefix sums for dewow
  std::vector<double> picks_;      // scratch: time zero per channel
  std::vector<double> sorted_;     // scratch: picks for the median
};

/// Causal background (mean-trace) removal over the last `window` columns (step 6 above).
/// Holds the columns of the sliding window: one instance per pipeline.
class BackgroundRemover {
 public:
  /// window >= 0; 0 passes columns through unchanged.
  explicit BackgroundRemover(int window);

  /// Subtracts, in place, the mean of the last min(n, window) columns (this one included,
  /// n = columns since the last reset) from each of the `size` values of `column`. A
  /// column of another size than the previous one starts afresh.
  void apply(float* column, size_t size);
  /// Forgets every column (the pipeline's window was emptied).
  void reset();
  int window() const { return window_; }

 private:
  int window_;
  size_t size_ = 0;
  int count_ = 0;              // columns held (<= window_)
  int head_ = 0;               // ring slot the next column goes to
  std::vector<float> ring_;    // window_ x size_
  std::vector<double> sum_;    // per value: sum of the held columns
};

}  // namespace edenet
