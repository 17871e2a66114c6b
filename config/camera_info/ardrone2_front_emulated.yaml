# The emulated AR.Drone 2.0 front camera as ardrone_emulator_node streams it: the simulator's
# front camera of config/sim.yaml, already 640x360 (84.1 deg horizontal field of view from the
# 92 deg diagonal lens, f = 320 / tan(42.05 deg) = 354.7729 px, centred, no distortion), streamed
# unscaled. Generated from ardrone_sim::streamIntrinsics(); test_emulator_config checks that it
# still matches config/sim.yaml.
image_width: 640
image_height: 360
camera_name: ardrone_front
camera_matrix:
  rows: 3
  cols: 3
  data: [354.7729088, 0.0, 319.5, 0.0, 354.7729088, 179.5, 0.0, 0.0, 1.0]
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
  data: [354.7729088, 0.0, 319.5, 0.0, 0.0, 354.7729088, 179.5, 0.0, 0.0, 0.0, 1.0, 0.0]
