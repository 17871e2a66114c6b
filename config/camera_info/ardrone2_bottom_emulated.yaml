# The emulated AR.Drone 2.0 bottom camera as ardrone_emulator_node streams it: the simulator's
# bottom camera of config/sim.yaml (320x240, the paper's 64 deg horizontal field of view, f =
# 160 / tan(32 deg) = 256.0535 px, centred, no distortion), upscaled 2x to 640x480 and cropped to
# the 640x360 stream (60 rows off the top and the bottom), as the real drone upscales its QVGA
# sensor: fx = fy = 2 f, cx = 2 (159.5 + 0.5) - 0.5, cy = 2 (119.5 + 0.5) - 0.5 - 60.
# Generated from ardrone_sim::streamIntrinsics(); test_emulator_config checks that it still matches
# config/sim.yaml. Give it to the driver (launch/include/emulator.launch does).
image_width: 640
image_height: 360
camera_name: ardrone_bottom
camera_matrix:
  rows: 3
  cols: 3
  data: [512.1070493, 0.0, 319.5, 0.0, 512.1070493, 179.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0, 0, 0, 0, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [512.1070493, 0.0, 319.5, 0.0, 0.0, 512.1070493, 179.5, 0.0, 0.0, 0.0, 1.0, 0.0]
