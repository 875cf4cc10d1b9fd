# An overlay of config/localizer.yaml in YAML 1.1 spellings: params.test loads it over the
# shipped file; the node and the offline reader must read the same configuration from it.
gps_prior: yes
publish_tf: off
remove_dc: False
first_break_threshold: .25
depth_bins: 0x20
gain_max: 1_000
