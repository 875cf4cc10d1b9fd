# One of the best-matching map entries for the current window.
uint32 map_entry             # index of the entry in the map file
float64 easting              # UTM easting of the entry (m), same zone as the parent message
float64 northing             # UTM northing of the entry (m)
float32 descriptor_distance  # L2 distance between query and entry descriptors (>= 0)
float32 score                # the filter's posterior weight of this place, in [0, 1]
