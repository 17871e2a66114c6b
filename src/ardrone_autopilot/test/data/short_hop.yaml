# A short waypoint flight for the node contract tests.
name: short_hop
waypoints:
  - {name: P, x: 1.0, y: 0.0, z: 0.8, speed: 0.3, hold: 30.0}
