# AR.Drone 1.0 bottom camera, 176x144 (QCIF). No published calibration exists here: a pinhole
# estimate from the 64 deg field of view Dijkshoorn & Visser (2011) give for this camera, read as
# horizontal: f = 88 / tan(32 deg) = 140.8 px, principal point at the centre, no distortion.
# Calibrate your own. Used by the driver for the decoded 1.0 bottom images (channel 1), by bags
# and by the simulator.
image_width: 176
image_height: 144
camera_name: ardrone_bottom
camera_matrix:
  rows: 3
  cols: 3
  data: [140.8, 0.0, 88.0, 0.0, 140.8, 72.0, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [140.8, 0.0, 88.0, 0.0, 0.0, 140.8, 72.0, 0.0, 0.0, 0.0, 1.0, 0.0]
