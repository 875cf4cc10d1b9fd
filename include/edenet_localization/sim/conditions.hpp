// Weather conditions of a run: how rain, snow and frost change the ground the radar sees.
// All numbers are documented in docs/simulator.md; presets are the single source.
#pragma once

#include <string>

namespace edenet::sim {

struct Condition {
  std::string name = "sunny";
  // Rain: infiltrated water raises eps_r near the surface, decaying with depth:
  //   eps(z) = eps_layer + w_layer * wet_delta_eps * exp(-z / wet_decay_m)
  //   att(z) = att_layer + w_layer * wet_delta_att_db_per_m * exp(-z / wet_decay_m)
  // (w_layer: the layer's wetting susceptibility, e.g. asphalt 0.3, granular base 1).
  double wet_delta_eps = 0.0;
  double wet_decay_m = 0.25;
  double wet_delta_att_db_per_m = 0.0;
  // Snow cover on the road: reduces the air gap, adds an air/snow and a snow/ground
  // reflection. Depth is a correlated field (mean, std, correlation length).
  double snow_depth_m = 0.0;
  double snow_depth_sigma_m = 0.0;
  double snow_corr_m = 25.0;
  double snow_eps = 1.8;
  // Frost: liquid water turned to ice (eps 80 -> 3.2) in the top frost_depth_m:
  //   eps' = eps - w_layer * frozen_eps_drop * (eps - 1),  att' = att * (1 - 0.6 w_layer)
  // with a sharp freezing front (a reflector) at frost_depth_m.
  double frost_depth_m = 0.0;
  double frozen_eps_drop = 0.35;
};

/// "sunny" | "rainy" | "snowy"; false if unknown.
bool conditionPreset(const std::string& name, Condition* out);

}  // namespace edenet::sim
