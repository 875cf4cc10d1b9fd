# The localizer's answer for one window: where the vehicle is in the prior map.
# Position is in UTM (WGS84) of the map; heading follows REP-103 (ENU yaw: 0 = east,
# counter-clockwise positive, radians).

uint8 STATUS_INITIALIZING = 0   # rolling window not yet full; no position
uint8 STATUS_LOST = 1           # no consistent match; position is the best guess, if any
uint8 STATUS_RELOCALIZING = 2   # a new hypothesis is gathering evidence
uint8 STATUS_TRACKING = 3       # filter has converged on one place

std_msgs/Header header          # stamp = stamp of the newest sweep in the window
uint8 status

float64 easting                 # UTM easting (m)
float64 northing                # UTM northing (m)
uint8 utm_zone                  # 1..60
bool northern_hemisphere
float64 heading                 # ENU yaw (rad); meaningful only when heading_valid
bool heading_valid
float64 position_stddev_m       # 1-sigma horizontal spread of the filter (m)

float32 confidence              # calibrated probability in [0, 1] that the position is within
                                # 2 m of the truth
uint32 map_entry                # index of the matched map entry
float32 descriptor_distance     # L2 descriptor distance to that entry
string map_id                   # fingerprint of the map the answer refers to

LocalizationCandidate[] candidates   # the top-k retrievals, best first
