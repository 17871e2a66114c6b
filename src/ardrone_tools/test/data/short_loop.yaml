# A short closed loop for the map-reuse and kidnapped tests: 2 m x 2 m next to the gym's landmark A
# (take-off point), about 20 s at the eight's 0.8 m and 0.45 m/s. Format: config/flights/eight.yaml.
name: short_loop
description: 2 m x 2 m loop from landmark A (localizer tests)
closed: true
defaults: {z: 0.8, yaw: 0.0, speed: 0.45, hold: 0.0}
waypoints:
  - {name: A, x: 0.0, y: 1.0}
  - {name: B, x: -2.0, y: 1.0}
  - {name: C, x: -2.0, y: -1.0}
  - {name: D, x: 0.0, y: -1.0}
