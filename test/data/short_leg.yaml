# A short flight for the suite's bag round-trip test: take off at A (0, 1), fly 2 m along x and
# back, land. Waypoint format: config/flights/eight.yaml.
name: short_leg
description: 2 m out and back from landmark A (bag round-trip test)
closed: false
defaults: {z: 0.8, yaw: 0.0, speed: 0.5, hold: 0.0}
waypoints:
  - {name: A, x: 0.0, y: 1.0}
  - {name: out, x: 2.0, y: 1.0}
  - {name: back, x: 0.0, y: 1.0}
