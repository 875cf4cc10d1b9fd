#include "edenet_localization/sim/conditions.hpp"

namespace edenet::sim {

bool conditionPreset(const std::string& name, Condition* out) {
  Condition c;
  c.name = name;
  if (name == "sunny") {
    // Baseline moisture: the layer values of the world are the dry-season values.
  } else if (name == "rainy") {
    // A day after ~20 mm of rain: volumetric water content +~10 % at the surface
    // (Topp 1980: eps 6 -> ~11), infiltration front e-folding over 25 cm; water's
    // conductivity adds loss.
    c.wet_delta_eps = 5.0;
    c.wet_decay_m = 0.25;
    c.wet_delta_att_db_per_m = 6.0;
  } else if (name == "snowy") {
    // Packed snow on the road (eps 1.8, density ~0.4 g/cm3 by Looyenga) 8 +- 3 cm deep,
    // and soil frozen to 30 cm.
    c.snow_depth_m = 0.08;
    c.snow_depth_sigma_m = 0.03;
    c.snow_eps = 1.8;
    c.frost_depth_m = 0.30;
  } else {
    return false;
  }
  *out = c;
  return true;
}

}  // namespace edenet::sim
