# rockdem calibrate: micro-parameters fitted to data/targets/sandstone.yaml
rock: sandstone-sandvik
status: unreachable
material:
  k_n: 94562700.421149835 N/m
  k_T: 17354782.535967071 N/m
  R_n: 367.71282264419261 N
  R_T: 2941.7025633906032 N
  friction: 0.5
  density: 2500 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
specimen:
  radius: 0.0017857142857142859 m
  radius_ratio: 1.5
  resolution: 14  # particles across the specimen diameter, D/(2r)
  bond_gap: 0.10000000000000001
  ucs: {shape: cylinder, diameter: 50 mm, height: 100 mm}
  brazilian: {shape: disc, diameter: 50 mm, height: 25 mm}
damping: {local: 0.69999999999999996, viscous: 0}
loading:
  dimensionless_rate: 0.0040000000000000001  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.40088598093932931 1/s
  brazilian_strain_rate: 0.80177196187865862 1/s
  approach_factor: 4
time_step: {safety: 0.90000000000000002}
dimensionless:
  k_T/k_n: 0.18352672310197171
  R_T/R_n: 7.9999999516934492
  R_n/(k_n r): 0.002177594122879893  # breaking stretch of the result
  E r/k_n: 0.35294042842853685
  sigma_c r^2/R_n: 0.67425892635002627
  sigma_t r^2/R_n: 0.12468259496171498  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18926.551160307812 MPa, std: 318.53345572766614 MPa, n: 3, val