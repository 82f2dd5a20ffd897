# Brazilian test of the seed paper's sandstone (cases/sandstone/README.md).
material:
  k_n: 5.4e6 N/m
  k_T: 2.16e6 N/m
  R_n: 86 N
  R_T: 86 N
  friction: 0.5
  density: 2500 kg/m^3
specimen:
  packing: random
  shape: disc
  diameter: 20 mm
  height: 10 mm         # the disc's thickness, t/D = 0.5
  radius: 0.6 mm
  radius_ratio: 1.5
  seed: 1
  flat_angle: 20        # degrees subtended by each loading flat
loading:
  strain_rate: 2.5      # platen closure speed / D [1/s]
  max_strain: 0.1
  stop_fraction: 0.7
damping:
  local: 0.7
  viscous: 0.0
time_step:
  safety: 0.9
