# New or changed cells of the feature map (paper section 3.3.2, eq. 9-10), in the map frame.

uint8 FORMAT_FLOAT32=0
uint8 FORMAT_BINARY=1

Header header                       # stamp: last update; frame_id: map
float64 cell_size                   # m, edge length of a grid cell
string descriptor_type              # extractor name
uint8 descriptor_format             # FORMAT_*
uint32 descriptor_length            # elements per descriptor

int32[] cell_x                      # cell index along x (eq. 9)
int32[] cell_y                      # cell index along y
float32[] x                         # m, feature position on the floor
float32[] y                         # m
float32[] response                  # detector response of the kept feature
uint8[] descriptor_data             # row-major, one row per cell
