# One sweep of a ground-penetrating-radar antenna array: every channel's trace, recorded
# at (nearly) the same instant. This is the contract every tool of the package speaks:
# the simulator and importers write it, the map builder, localizer and evaluator read it.
#
# header.stamp    : time of the sweep (for a multiplexed array, the middle of the sweep).
# header.frame_id : the antenna array frame. Its origin is the array centre on the
#                   ground-facing side; x forward, y left, z up (REP-103).
#
# Layout of `data`: channel-major, C*D float32 values,
#     data[c * samples + d]   = channel c, time sample d
# Channel c sits at lateral offset y_c = ((channels - 1) / 2 - c) * channel_spacing_m
# in the array frame, so channel 0 is the leftmost element looking forward.
# Sample d was recorded d * sample_interval_ns after the start of the trace (the unit's
# own time base; time-zero alignment is part of preprocessing, not of the message).
# Amplitudes are in the unit's raw scale (e.g. 16-bit counts or mV), before any gain
# other than what the radar unit applied in hardware.
#
# Examples: GROUNDED-style array 11 x 369, CMU-GPR (Noggin 500) 1 x 201.

std_msgs/Header header
uint32 channels              # C >= 1
uint32 samples               # D >= 2, samples per channel
float64 sample_interval_ns   # time between consecutive samples (> 0)
float64 channel_spacing_m    # lateral distance between adjacent channels (0 when C == 1)
float32[] data               # C * D values, channel-major (see above)
