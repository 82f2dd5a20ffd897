# Linear cutting variant of the pick case: the same pick and rock, a straight cut at constant
# depth, the set-up of the trend studies (force against depth of cut and attack angle) and of
# the shortened test (tests/test_case_cutting.cpp, data/reference/cutting_short.yaml).
rock:
  params: ../../data/params/sandstone.yaml
  radius: 2.0 mm
block: {length: 80 mm, width: 70 mm, height: 40 mm, seed: 1, fixed_layer: 2}
tool: {type: pick, cone_angle: 80 deg, tip_radius: 1 mm, insert_diameter: 22 mm, friction: 0.3}
motion: {type: linear, depth: 8 mm, speed: 2 m/s, attack_angle: 50 deg}
time_step: {estimate: spectral, spectral_interval: 8}  # Lanczos estimate (steps 1.7x the element bound's) at every 8th list build (docs/cutting.md, "Stop 50")
output: {snapshots: 4, samples: 1000}
