// Noise-free received signal of one channel, before the receiver's gain: direct coupling
// and antenna ringing, the snow and ground-surface echoes, every layer interface and the
// freezing front (planar reflectors), and the scatterers in the beam footprint.
// The physics, with every number, is written down in docs/simulator.md.
#pragma once

#include <vector>

#include "edenet_localization/sim/conditions.hpp"
#include "edenet_localization/sim/random_field.hpp"
#include "edenet_localization/sim/sensor.hpp"
#include "edenet_localization/sim/soil.hpp"
#include "edenet_localization/sim/wavelet.hpp"
#include "edenet_localization/sim/world.hpp"

namespace edenet::sim {

/// What to synthesise (tests switch parts off to isolate one echo).
struct SynthParts {
  bool direct = true;     ///< direct coupling + ringing tail
  bool surface = true;    ///< snow-surface and ground-surface echoes
  bool layers = true;     ///< interfaces and freezing front
  bool scatterers = true;
};

class TraceSynth {
 public:
  /// `channel_delay_ns[c]` is added to every arrival of channel c (cable delay + the
  /// run's time-zero drift). The world must outlive the synthesiser.
  TraceSynth(const World& world, const SensorConfig& sensor, const Condition& condition,
             std::vector<double> channel_delay_ns, SynthParts parts = SynthParts());

  /// Adds channel c's signal at route coordinates (s, l) / world point p into trace
  /// (sensor.samples values, zeroed by the caller). `s_centre` is the array centre's arc
  /// length (the scatterer bucket shared by all channels of a sweep); `dh` moves this
  /// antenna up (+) from its nominal height (suspension bounce and roll).
  void channel(int c, double s_centre, double s, double l, const geo::Point2& p, float* trace,
               double dh = 0.0) const;

  /// Two-way time (ns after the transmit instant, without channel delay) of an echo
  /// from a point at depth d and horizontal offset x, via Fermat's principle through
  /// the air gap and the soil column at (s, l); also returns the soil ray angle.
  double pointTravelTime(double s, double l, double depth, double offset, double* angle_rad = nullptr) const;

  const Medium& medium() const { return medium_; }
  const WaveletTable& wavelet() const { return wavelet_; }
  /// Attenuation is taken proportional to frequency (constant Q), which lowers the
  /// wavelet's peak frequency: ratio new/old peak after `two_way_db` of loss at f.
  static double peakFrequencyRatio(double two_way_db);
  /// The tabulated wavelet nearest to that peak frequency (a bank of kBank tables from f
  /// down to kBankMinRatio f, built once).
  const WaveletTable& waveletFor(double two_way_db) const;
  /// Snow depth at (s, l) (0 unless snowy).
  double snowDepth(double s, double l) const;

 private:
  struct Overburden {
    double h_air, h_snow;
  };
  Overburden overburden(double s, double l, double dh = 0.0) const;
  void addScatterer(const Scatterer& sc, const Column& col, const Overburden& ob, const geo::Point2& p,
                    double t0, double surface_trans, float* trace) const;

  const World& world_;
  SensorConfig sensor_;
  Medium medium_;
  static constexpr int kBank = 24;
  static constexpr double kBankMinRatio = 0.35;
  static double bankRatio(int i);
  WaveletTable wavelet_;
  std::vector<WaveletTable> bank_;
  std::vector<double> delay_;
  SynthParts parts_;
  RandomField snow_field_;
  std::vector<std::vector<float>> direct_;  // per channel: direct coupling + ringing
  double n_snow_ = 1.0, tan_cut_ = 1.7, inv_beam2_ = 1.0, cut_rad_ = 1.0;
};

/// Fermat's principle through two media: a ray from height h above the surface to a
/// point at depth d below it, horizontally x away; index 1 above, n below. Returns the
/// optical path length (m) and the horizontal distance from the antenna to the point
/// where the ray crosses the surface.
double refractedPath(double h, double d, double x, double n, double* x_surface);

}  // namespace edenet::sim
