# The paper's hover experiment (section 4.1.1): take off, let the drone hold its position for
# 35 s with no control signal (the drone's own hover), land. The paper repeats it 10 times.
# Format: see fig9_pulses.yaml.
name: hover_35s
description: 35 s hover (paper section 4.1.1)
maneuver:
  - {t_ms: 0, action: takeoff}
  - {t_ms: 5000, action: hover}
  - {t_ms: 40000, action: land}
