# Static mounting of the AR.Drone's sensors in base_link (REP-103: x forward, y left, z up).
# Read by the driver and the simulator, which publish these as static tf; the maps and the
# localizer take them from tf. Each entry: translation xyz in m, rotation as a quaternion xyzw.
frames:
  # Bottom camera, optical frame (z along the lens = down; image x = drone right, image y = drone back,
  # so the top of the image points to the nose).
  bottom_camera: {xyz: [0.0, 0.0, -0.03], xyzw: [0.7071067811865476, -0.7071067811865476, 0.0, 0.0]}
  # Front camera, optical frame (z forward, image x = drone right, image y = down).
  front_camera: {xyz: [0.21, 0.0, 0.0], xyzw: [-0.5, 0.5, -0.5, 0.5]}
  # Sonar, sensor_msgs/Range convention: the beam runs along +x of sonar_link, here straight down.
  sonar_link: {xyz: [0.0, 0.0, -0.03], xyzw: [0.0, 0.7071067811865476, 0.0, 0.7071067811865476]}
