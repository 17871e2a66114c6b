# Keypoints and descriptors of one camera frame, extracted once and shared by the feature map and
# the localizer. Pixel coordinates are in the raw (distorted) image.

uint8 FORMAT_FLOAT32=0              # descriptor_data holds little-endian float32 values
uint8 FORMAT_BINARY=1               # descriptor_data holds bytes compared by Hamming distance

Header header                       # stamp and frame_id of the image (bottom_camera)
uint32 image_width                  # px
uint32 image_height                 # px
string descriptor_type              # extractor name, e.g. SIFT, ORB, AKAZE
uint8 descriptor_format             # FORMAT_*
uint32 descriptor_length            # elements per descriptor (floats or bytes)

float32[] x                         # px, keypoint centre
float32[] y                         # px
float32[] size                      # px, keypoint diameter
float32[] angle                     # deg, orientation (-1 if none)
float32[] response                  # detector response (higher = stronger)
int32[] octave                      # pyramid octave
uint8[] descriptor_data             # row-major, one row per keypoint
