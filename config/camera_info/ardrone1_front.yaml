# AR.Drone 1.0 front camera, 320x240 (QVGA) stream. No published calibration exists here: a pinhole
# estimate from the 1.x developer guide's "90 degrees angle lens", read as a 90 deg diagonal FOV:
# f = (diagonal 400 px / 2) / tan(45 deg) = 200 px, principal point at the centre, no distortion.
# Good enough to start with; calibrate your own. Used by the driver for the decoded 1.0 front images
# (channel 0), by bags and by the simulator.
image_width: 320
image_height: 240
camera_name: ardrone_front
camera_matrix:
  rows: 3
  cols: 3
  data: [200.0, 0.0, 160.0, 0.0, 200.0, 120.0, 0.0, 0.0, 1.0]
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
  data: [200.0, 0.0, 160.0, 0.0, 0.0, 200.0, 120.0, 0.0, 0.0, 0.0, 1.0, 0.0]
