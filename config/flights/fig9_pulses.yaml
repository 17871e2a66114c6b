# The paper's Figure 8/9 maneuver (section 4.1.2): pitch pulses of s = 0.15 lasting 0.1, 1, 2, 3
# and 5 s, each followed by a null signal long enough to stop (8 s: zero tilt, not hover, so only
# drag brakes, as in the paper's model), then the same pulse backwards. Played open loop against
# the clock by ardrone_autopilot (the same script on the simulator and the real drone).
#
# Maneuver flight format (refused before take-off on any error):
#   maneuver: list of time points, strictly increasing:
#     t_ms:   ms since the script started (whole number >= 0)
#     action: takeoff | land | hover | move
#             hover = the drone's own position hold (all-zero cmd_vel);
#             move  = the native signals below, held until the next time point; a move with all
#                     signals zero is a null signal (zero tilt, not hover)
#     roll, pitch, gaz, yaw: AR.Drone native control signals in [-1, 1] (move only; default 0):
#             pitch < 0 = nose down = forward, roll < 0 = bank left, gaz > 0 = climb,
#             yaw < 0 = turn left. cmd_vel gets linear.x = -pitch, linear.y = -roll,
#             linear.z = gaz, angular.z = -yaw (ardrone_autonomy semantics).
#   The script must take off before moving and end with land.
name: fig9_pulses
description: forward/backward pitch pulses of s = 0.15 for 0.1, 1, 2, 3, 5 s (paper Figures 8 and 9)
maneuver:
  - {t_ms: 0, action: takeoff}
  - {t_ms: 5000, action: move, pitch: -0.15}
  - {t_ms: 5100, action: move}
  - {t_ms: 13100, action: move, pitch: 0.15}
  - {t_ms: 13200, action: move}
  - {t_ms: 21200, action: move, pitch: -0.15}
  - {t_ms: 22200, action: move}
  - {t_ms: 30200, action: move, pitch: 0.15}
  - {t_ms: 31200, action: move}
  - {t_ms: 39200, action: move, pitch: -0.15}
  - {t_ms: 41200, action: move}
  - {t_ms: 49200, action: move, pitch: 0.15}
  - {t_ms: 51200, action: move}
  - {t_ms: 59200, action: move, pitch: -0.15}
  - {t_ms: 62200, action: move}
  - {t_ms: 70200, action: move, pitch: 0.15}
  - {t_ms: 73200, action: move}
  - {t_ms: 81200, action: move, pitch: -0.15}
  - {t_ms: 86200, action: move}
  - {t_ms: 94200, action: move, pitch: 0.15}
  - {t_ms: 99200, action: move}
  - {t_ms: 107200, action: hover}
  - {t_ms: 109200, action: land}
