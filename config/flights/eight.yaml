# The paper's Figure 10 flight: an 8-shape of two 6 m x 2 m loops sharing their middle edge
# (x = 0). One round A -> B -> C -> D -> E (= A) -> F -> G -> D -> A is 32 m, about 75 s at
# 0.8 m altitude; `closed: true` returns to A at the end, and rounds:=N repeats it.
#
# Waypoint flight format (read by ardrone_autopilot, refused before take-off on any error):
#   name, description: free text
#   closed:   true = one round ends back at the first waypoint; default false
#   defaults: z, yaw, speed, hold applied to every waypoint that does not give its own
#   waypoints: list of
#     name:  label used in messages and by the tests (optional)
#     x, y:  position in map, m (the world's landmark coordinates)
#     z:     altitude, m
#     yaw:   heading held on the leg to this waypoint, rad, counter-clockwise from map x; default 0
#     speed: cruise speed on the leg that ends here, m/s (> 0)
#     hold:  time to hold position once reached, s; default 0
# A maneuver flight has `maneuver:` instead (see hover_35s.yaml).
name: eight
description: Dijkshoorn and Visser (2011) Figure 10 8-shape over the gym landmarks A-G
closed: true
defaults: {z: 0.8, yaw: 0.0, speed: 0.45, hold: 0.0}
waypoints:
  - {name: A, x: 0.0, y: 1.0}
  - {name: B, x: -6.0, y: 1.0}
  - {name: C, x: -6.0, y: -1.0}
  - {name: D, x: 0.0, y: -1.0}
  - {name: E, x: 0.0, y: 1.0}
  - {name: F, x: 6.0, y: 1.0}
  - {name: G, x: 6.0, y: -1.0}
  - {name: D, x: 0.0, y: -1.0}
