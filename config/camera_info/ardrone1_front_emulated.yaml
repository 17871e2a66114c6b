# The emulated AR.Drone 1.0 front camera as ardrone_emulator_node streams it (drone_model 1): the
# simulator's 1.0 front camera (320x240, 80.3 deg horizontal field of view from a 93 deg diagonal
# lens, f = 160 / tan(40.15 deg) = 189.6699 px, centred, no distortion), sent as it is in the UVLC
# picture. Give it to the driver (launch/include/emulator.launch model:=1 does).
image_width: 320
image_height: 240
camera_name: ardrone_front
camera_matrix:
  rows: 3
  cols: 3
  data: [189.6699226, 0.0, 159.5, 0.0, 189.6699226, 119.5, 0.0, 0.0, 1.0]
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
  data: [189.6699226, 0.0, 159.5, 0.0, 0.0, 189.6699226, 119.5, 0.0, 0.0, 0.0, 1.0, 0.0]
