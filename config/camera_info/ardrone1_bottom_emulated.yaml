# The emulated AR.Drone 1.0 bottom camera as ardrone_emulator_node streams it (drone_model 1): the
# simulator's 1.0 bottom camera (176x144, the paper's 64 deg horizontal field of view, f = 88 /
# tan(32 deg) = 140.8294 px, centred, no distortion), sent as it is in the UVLC picture (no
# rescaling on a 1.0). Give it to the driver (launch/include/emulator.launch model:=1 does).
image_width: 176
image_height: 144
camera_name: ardrone_bottom
camera_matrix:
  rows: 3
  cols: 3
  data: [140.8294386, 0.0, 87.5, 0.0, 140.8294386, 71.5, 0.0, 0.0, 1.0]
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
  data: [140.8294386, 0.0, 87.5, 0.0, 0.0, 140.8294386, 71.5, 0.0, 0.0, 0.0, 1.0, 0.0]
