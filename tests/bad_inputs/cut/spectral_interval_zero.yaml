rock:
  material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: 2500 kg/m^3}
  calibrated_radius: 0.7 mm
  radius: 2.0 mm
block: {length: 80 mm, width: 70 mm, height: 40 mm, seed: 1, fixed_layer: 2}
tool: {type: pick, cone_angle: 80 deg, tip_radius: 1 mm, insert_diameter: 22 mm, friction: 0.3}
motion: {type: linear, depth: 8 mm, speed: 2 m/s, attack_angle: 50 deg}
time_step: {estimate: spectral, spectral_interval: 0}  # builds per estimate: 1 to 1000
