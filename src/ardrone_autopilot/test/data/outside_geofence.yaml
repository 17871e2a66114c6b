# A flight the autopilot must refuse before take-off: waypoint 1 lies outside the geofence.
name: outside_geofence
waypoints:
  - {name: near, x: 0.0, y: 0.0, z: 0.8, speed: 0.5}
  - {name: far, x: 20.0, y: 0.0, z: 0.8, speed: 0.5}
