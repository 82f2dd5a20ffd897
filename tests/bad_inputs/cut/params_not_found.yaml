rock:
  params: nowhere.yaml
  radius: 2.0 mm
block: {length: 80 mm, width: 70 mm, height: 40 mm, seed: 1, fixed_layer: 2}
tool: {type: pick, cone_angle: 80 deg, tip_radius: 1 mm, insert_diameter: 22 mm, friction: 0.3}
motion: {type: linear, depth: 8 mm, speed: 2 m/s, attack_angle: 50 deg}
