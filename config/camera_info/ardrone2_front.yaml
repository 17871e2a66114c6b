# AR.Drone 2.0 front camera, 640x360 live stream (H264_360P). Sample calibration published with
# ardrone_autonomy (AutonomyLab/ardrone_autonomy, data/camera_info/ardrone_front.yaml), as quoted in
# docs/PROTOCOL.md §6; it is one drone's calibration, not yours: calibrate your own
# (camera_calibration) and save it here or in ~/.ros/camera_info/ardrone_front.yaml.
# cy = 135.9 is far from the image centre (180) in that sample; check it on your drone.
image_width: 640
image_height: 360
camera_name: ardrone_front
camera_matrix:
  rows: 3
  cols: 3
  data: [569.9, 0.0, 331.4, 0.0, 568.0, 135.9, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.527, 0.274, 0.021, -0.0064, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [569.9, 0.0, 331.4, 0.0, 0.0, 568.0, 135.9, 0.0, 0.0, 0.0, 1.0, 0.0]
