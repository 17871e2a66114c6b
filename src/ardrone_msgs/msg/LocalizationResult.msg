# The outcome of matching one bottom-camera frame against the feature map (paper section 3.4).

Header header                       # stamp: the camera frame's stamp; frame_id: map
bool success                        # true when a fix was published on /localizer/pose
string status                       # why not, when success is false (few features, low confidence, ...)
string mode                         # paper or refined (config/localizer.yaml)
bool lost                           # the localizer is lost after this frame (whole-map search)
bool found                          # this frame ended a lost spell
bool relocalized                    # the fix comes from the whole-map search, not the window

uint32 frame_features               # features extracted from the frame
uint32 map_features                 # feature-map cells searched (the window, or the whole map when lost)
uint32 matches                      # descriptor matches (eq. 11)
uint32 inliers                      # matches consistent with the best translation
uint32 ransac_iterations            # iterations performed

float64 confidence                  # c_T of the best translation (eq. 17), 1 = perfect
geometry_msgs/Vector3 translation   # m, T_best in map (eq. 13-14), z = 0
float64 sigma_x                     # m, eq. 15
float64 sigma_y                     # m, eq. 16
bool yaw_corrected                  # Kabsch rotation applied (confidence exceptionally high)
float64 yaw_correction              # rad, Kabsch rotation added to the estimated yaw

geometry_msgs/Pose2D estimated      # EKF pose at the frame's stamp (x, y in m, theta in rad)
geometry_msgs/Pose2D corrected      # estimated + T (+ yaw correction)
float64 latency                     # s, from the frame's stamp to this result
