#include "edenet_localization/core/preprocess.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <utility>
#include <sstream>
#include <stdexcept>

namespace edenet {

const char* timeZeroModeName(TimeZeroMode mode) {
  switch (mode) {
    case TimeZeroMode::kFixed: return "fixed";
    case TimeZeroMode::kFirstBreak: return "first_break";
    case TimeZeroMode::kFirstBreakCommon: return "first_break_common";
  }
  return "unknown";
}

bool parseTimeZeroMode(const std::string& text, TimeZeroMode* mode) {
  for (TimeZeroMode m :
       {TimeZeroMode::kFixed, TimeZeroMode::kFirstBreak, TimeZeroMode::kFirstBreakCommon}) {
    if (text == timeZeroModeName(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

const char* normalizationName(Normalization mode) {
  return mode == Normalization::kZScore ? "zscore" : "none";
}

bool parseNormalization(const std::string& text, Normalization* mode) {
  for (Normalization m : {Normalization::kNone, Normalization::kZScore}) {
    if (text == normalizationName(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

namespace {
bool finite(double v) { return std::isfinite(v); }

std::string bad(const char* name, double value, const char* allowed) {
  std::ostringstream s;
  s << name << " = " << value << ": " << allowed;
  return s.str();
}
}  // namespace

std::string PreprocessConfig::validate() const {
  // Upper bounds are physical: GPR time windows are at most a few microseconds, and a gain
  // beyond 10 dB/ns or 1e6 overall only amplifies numerical noise (1e308 dB/ns once gave
  // degenerate ~1e-36 descriptors). A value outside is a typo or a corrupted file.
  if (!finite(dewow_window_ns) || dewow_window_ns < 0 || dewow_window_ns > 1e4)
    return bad("dewow_window_ns", dewow_window_ns, "must be in [0, 1e4] (0 disables dewow)");
  if (!finite(time_zero_ns) || time_zero_ns < 0 || time_zero_ns > 1e5)
    return bad("time_zero_ns", time_zero_ns, "must be in [0, 1e5]");
  if (!finite(first_break_threshold) || first_break_threshold <= 0 || first_break_threshold > 1)
    return bad("first_break_threshold", first_break_threshold, "must be in (0, 1]");
  if (!finite(first_break_offset_ns) || first_break_offset_ns < 0 || first_break_offset_ns > 1e4)
    return bad("first_break_offset_ns", first_break_offset_ns, "must be in [0, 1e4]");
  if (!finite(crop_start_ns) || crop_start_ns < 0)
    return bad("crop_start_ns", crop_start_ns, "must be >= 0");
  if (!finite(crop_end_ns) || crop_end_ns <= crop_start_ns || crop_end_ns > 1e5)
    return bad("crop_end_ns", crop_end_ns, "must be > crop_start_ns and <= 1e5");
  if (depth_bins < 2 || depth_bins > 4096)
    return bad("depth_bins", depth_bins, "must be in [2, 4096]");
  if (!finite(gain_linear_per_ns) || gain_linear_per_ns < 0 || gain_linear_per_ns > 100)
    return bad("gain_linear_per_ns", gain_linear_per_ns, "must be in [0, 100]");
  if (!finite(gain_exp_db_per_ns) || gain_exp_db_per_ns < 0 || gain_exp_db_per_ns > 10)
    return bad("gain_exp_db_per_ns", gain_exp_db_per_ns, "must be in [0, 10]");
  if (!finite(gain_max) || gain_max < 1 || gain_max > 1e6)
    return bad("gain_max", gain_max, "must be in [1, 1e6]");
  if (!finite(agc_window_ns) || agc_window_ns < 0 || agc_window_ns > 1e4)
    return bad("agc_window_ns", agc_window_ns, "must be in [0, 1e4] (0 disables the AGC)");
  if (!finite(agc_max_gain) || agc_max_gain < 1 || agc_max_gain > 1e6)
    return bad("agc_max_gain", agc_max_gain, "must be in [1, 1e6]");
  if (background_window < 0 || background_window > 100000)
    return bad("background_window", background_window, "must be in [0, 100000] columns (0 disables it)");
  return "";
}

std::string PreprocessConfig::canonical() const {
  std::ostringstream s;
  s << std::setprecision(17) << "remove_dc=" << (remove_dc ? 1 : 0)
    << ";dewow_window_ns=" << dewow_window_ns << ";time_zero_mode=" << timeZeroModeName(time_zero_mode)
    << ";time_zero_ns=" << time_zero_ns << ";first_break_threshold=" << first_break_threshold
    << ";first_break_offset_ns=" << first_break_offset_ns << ";crop_start_ns=" << crop_start_ns
    << ";crop_end_ns=" << crop_end_ns << ";depth_bins=" << depth_bins
    << ";gain_linear_per_ns=" << gain_linear_per_ns << ";gain_exp_db_per_ns=" << gain_exp_db_per_ns
    << ";gain_max=" << gain_max;
  // Only when on: maps and weights made before the AGC existed keep their fingerprints.
  if (agc_window_ns > 0) s << ";agc_window_ns=" << agc_window_ns << ";agc_max_gain=" << agc_max_gain;
  s << ";background_window=" << background_window << ";normalization=" << normalizationName(normalization);
  return s.str();
}

std::string canonicalDifferences(const std::string& a, const std::string& b, const std::string& a_name,
                                 const std::string& b_name) {
  auto pairs = [](const std::string& text) {
    std::vector<std::pair<std::string, std::string>> out;
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ';');) {
      const size_t eq = item.find('=');
      out.emplace_back(item.substr(0, eq), eq == std::string::npos ? "" : item.substr(eq + 1));
    }
    return out;
  };
  const auto pa = pairs(a), pb = pairs(b);
  auto value = [](const std::vector<std::pair<std::string, std::string>>& p, const std::string& key) {
    for (const auto& kv : p)
      if (kv.first == key) return kv.second;
    return std::string("off");
  };
  std::vector<std::string> keys;  // a's order, then b's keys a lacks
  for (const auto* p : {&pa, &pb})
    for (const auto& kv : *p)
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  std::string out;
  for (const std::string& k : keys) {
    const std::string va = value(pa, k), vb = value(pb, k);
    if (va != vb) out += (out.empty() ? "" : "; ") + k + ": " + va + " in " + a_name + ", " + vb + " " + b_name;
  }
  return out;
}

Preprocessor::Preprocessor(const PreprocessConfig& config) : config_(config) {
  const std::string error = config_.validate();
  if (!error.empty()) throw std::invalid_argument("preprocessing parameter " + error);
  // Gain is applied per output bin at the bin-centre time: it varies slowly against the
  // bin width, so this equals gaining every raw sample to second order, at D' cost.
  const double width = config_.binNs();
  gain_table_.resize(config_.depth_bins);
  for (int j = 0; j < config_.depth_bins; ++j) {
    gain_table_[j] = static_cast<float>(gainAt(config_.crop_start_ns + (j + 0.5) * width));
  }
  if (config_.agc_window_ns > 0) {
    agc_half_bins_ = static_cast<int>(std::lround(config_.agc_window_ns / width / 2.0));
    agc_prefix_.resize(config_.depth_bins + 1);
  }
}

void Preprocessor::applyAgc(float* bins) {
  const int n = config_.depth_bins;
  agc_prefix_[0] = 0.0;
  for (int j = 0; j < n; ++j) agc_prefix_[j + 1] = agc_prefix_[j] + static_cast<double>(bins[j]) * bins[j];
  const double rms = std::sqrt(agc_prefix_[n] / n);
  if (rms == 0.0) return;
  const double floor = rms / config_.agc_max_gain;
  for (int j = 0; j < n; ++j) {
    const int lo = std::max(0, j - agc_half_bins_);
    const int hi = std::min(n, j + agc_half_bins_ + 1);
    const double envelope = std::sqrt(std::max(0.0, agc_prefix_[hi] - agc_prefix_[lo]) / (hi - lo));
    bins[j] = static_cast<float>(bins[j] * rms / std::max(envelope, floor));
  }
}

double Preprocessor::gainAt(double t_ns) const {
  if (t_ns <= 0) return 1.0;
  const double g = (1.0 + config_.gain_linear_per_ns * t_ns) *
                   std::pow(10.0, config_.gain_exp_db_per_ns * t_ns / 20.0);
  return std::min(g, config_.gain_max);
}

double Preprocessor::pickFirstBreak(const float* trace, int samples, double dt_ns) const {
  float peak = 0.0f;
  for (int d = 0; d < samples; ++d) peak = std::max(peak, std::fabs(trace[d]));
  if (peak == 0.0f) return 0.0;  // a flat trace has no first break: keep the unit's zero
  const float level = static_cast<float>(config_.first_break_threshold) * peak;
  int first = 0;
  while (std::fabs(trace[first]) < level) ++first;  // terminates: the peak reaches level
  return std::max(0.0, first * dt_ns - config_.first_break_offset_ns);
}

void Preprocessor::resampleTrace(const float* trace, int samples, double dt_ns, double t0_ns,
                                 float* out) const {
  // Sample k stands for the cell [k - 1/2, k + 1/2) * dt. In cell units u = t / dt + 1/2
  // sample k covers [k, k + 1); each output bin is the mean over its [u_a, u_b).
  const int bins = config_.depth_bins;
  const double width_ns = config_.binNs();
  const double width_u = width_ns / dt_ns;
  for (int j = 0; j < bins; ++j) {
    const double ua = (t0_ns + config_.crop_start_ns + j * width_ns) / dt_ns + 0.5;
    const double ub = ua + width_u;
    const int k_begin = std::max(0, static_cast<int>(std::floor(ua)));
    const int k_end = std::min(samples, static_cast<int>(std::ceil(ub)));
    double acc = 0.0;
    for (int k = k_begin; k < k_end; ++k) {
      const double overlap = std::min<double>(k + 1, ub) - std::max<double>(k, ua);
      if (overlap > 0) acc += overlap * trace[k];
    }
    out[j] = static_cast<float>(acc / width_u) * gain_table_[j];
  }
}

void Preprocessor::apply(const Sweep& sweep, float* out, std::vector<double>* time_zero_ns) {
  const int C = sweep.channels;
  const int D = sweep.samples;
  const double dt = sweep.sample_interval_ns;
  traces_.resize(static_cast<size_t>(C) * D);
  picks_.resize(C);
  const int half_wow = static_cast<int>(std::lround(config_.dewow_window_ns / dt / 2.0));

  for (int c = 0; c < C; ++c) {
    const float* raw = sweep.data.data() + static_cast<size_t>(c) * D;
    float* trace = traces_.data() + static_cast<size_t>(c) * D;
    double mean = 0.0;
    if (config_.remove_dc) {
      for (int d = 0; d < D; ++d) mean += raw[d];
      mean /= D;
    }
    for (int d = 0; d < D; ++d) trace[d] = static_cast<float>(raw[d] - mean);

    if (half_wow > 0) {
      // Centred running mean via prefix sums, window clipped at the record's ends.
      prefix_.assign(D + 1, 0.0);
      for (int d = 0; d < D; ++d) prefix_[d + 1] = prefix_[d] + trace[d];
      for (int d = 0; d < D; ++d) {
        const int lo = std::max(0, d - half_wow);
        const int hi = std::min(D, d + half_wow + 1);
        trace[d] -= static_cast<float>((prefix_[hi] - prefix_[lo]) / (hi - lo));
      }
    }
    picks_[c] = config_.time_zero_mode == TimeZeroMode::kFixed
                    ? config_.time_zero_ns
                    : pickFirstBreak(trace, D, dt);
  }

  if (config_.time_zero_mode == TimeZeroMode::kFirstBreakCommon) {
    sorted_.assign(picks_.begin(), picks_.end());
    std::nth_element(sorted_.begin(), sorted_.begin() + C / 2, sorted_.end());
    double median = sorted_[C / 2];
    if (C % 2 == 0) {
      median = 0.5 * (median + *std::max_element(sorted_.begin(), sorted_.begin() + C / 2));
    }
    std::fill(picks_.begin(), picks_.end(), median);
  }

  for (int c = 0; c < C; ++c) {
    float* bins = out + static_cast<size_t>(c) * config_.depth_bins;
    resampleTrace(traces_.data() + static_cast<size_t>(c) * D, D, dt, picks_[c], bins);
    if (agc_half_bins_ >= 0) applyAgc(bins);
  }
  if (time_zero_ns) *time_zero_ns = picks_;
}

BackgroundRemover::BackgroundRemover(int window) : window_(window) {
  if (window < 0) throw std::invalid_argument("background_window must be >= 0");
}

void BackgroundRemover::reset() {
  count_ = 0;
  head_ = 0;
  std::fill(sum_.begin(), sum_.end(), 0.0);
}

void BackgroundRemover::apply(float* column, size_t size) {
  if (window_ == 0) return;
  if (size != size_) {
    size_ = size;
    ring_.assign(static_cast<size_t>(window_) * size, 0.0f);
    sum_.assign(size, 0.0);
    count_ = 0;
    head_ = 0;
  }
  float* slot = ring_.data() + static_cast<size_t>(head_) * size;
  const bool full = count_ == window_;
  if (!full) ++count_;
  const double inv = 1.0 / count_;
  for (size_t k = 0; k < size; ++k) {
    // Running sums in double: the rounding of each add/remove is ~1e-16 of the sum, so
    // even 1e9 columns drift by far less than a float column's resolution.
    if (full) sum_[k] -= slot[k];
    slot[k] = column[k];
    sum_[k] += column[k];
    column[k] = static_cast<float>(column[k] - sum_[k] * inv);
  }
  head_ = (head_ + 1) % window_;
}

}  // namespace edenet
