# A short flight that stays in the air, for the rviz screenshot (test/test_rviz_screenshot.py and
# make demo's picture): take off at A (0, 1), fly 2 m along x and back, hover over A until stopped.
# The localizer matches the frames over A against the map made on the way out. Waypoint format:
# config/flights/eight.yaml.
name: rviz_hover
description: 2 m out and back from landmark A, then hover there (rviz screenshot)
closed: false
defaults: {z: 0.8, yaw: 0.0, speed: 0.5, hold: 0.0}
waypoints:
  - {name: A, x: 0.0, y: 1.0}
  - {name: out, x: 2.0, y: 1.0}
  - {name: back, x: 0.0, y: 1.0, hold: 150.0}
