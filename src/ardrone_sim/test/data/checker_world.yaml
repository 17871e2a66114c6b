# Test world: a 3 m x 3 m checkerboard of 0.1 m squares (5 mm/px), square corners on the 0.1 m
# grid of the world, one box for the sonar and the renderer, two landmarks.
floor: {image: checker_floor.png, resolution: 0.005, origin: [-1.5, -1.5]}
obstacles:
  - {x: 0.8, y: 0.0, size_x: 0.4, size_y: 0.6, height: 0.3}
landmarks:
  A: [0.0, 0.0]
  B: [-1.0, 0.5]
