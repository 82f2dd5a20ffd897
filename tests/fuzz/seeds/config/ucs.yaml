# Unconfined compression of the seed paper's sandstone (cases/sandstone/README.md).
# Micro-parameters: the paper's, unchanged. The particle radius is not in the paper: 0.6 mm
# is the radius at which these bond strengths give the measured UCS (see README.md).
material:
  k_n: 5.4e6 N/m
  k_T: 2.16e6 N/m
  R_n: 86 N
  R_T: 86 N
  friction: 0.5
  density: 2500 kg/m^3
specimen:
  packing: random
  shape: cylinder
  diameter: 20 mm
  height: 40 mm
  radius: 0.6 mm
  radius_ratio: 1.5
  seed: 1
loading:
  strain_rate: 2.5      # 1/s; within 1 % of the result at half the rate (docs/laboratory.md)
  max_strain: 0.1
  stop_fraction: 0.7    # stop once the stress is below 70 % of the peak
damping:
  local: 0.7
  viscous: 0.0
time_step:
  safety: 0.9
