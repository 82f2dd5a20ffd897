# Linear cutting test with a 17-inch constant-cross-section TBM disc cutter on a granite
# calibrated first (data/targets/granite.yaml -> data/params/granite.yaml; the seed paper's
# Herrenknecht granite is not characterised in its text, so a representative granite is used).
# Two parallel passes at 60 mm spacing: the second cuts next to the first groove, as the
# discs of a cutterhead do; its forces are the result and the CSM model's spacing is 60 mm.
# Conditions are chosen, representative of linear cutting machine tests: 6 mm penetration,
# 2 m/s (the test machines run at ~0.1-0.3 m/s; the forces of this rate-independent model do
# not depend on it while inertia stays small, rho v^2 = 0.01 MPa << sigma_t). See README.md.
rock:
  params: ../../data/params/granite.yaml
  radius: 2 mm          # not converged: 2.5 mm gives 1.6x its thrust, 1.6 mm 0.91x, 1.25 mm 0.80x (docs/cutting.md, "Stops 40-42")
block: {length: 120 mm, width: 150 mm, height: 30 mm, seed: 1, fixed_layer: 2}
tool:
  type: disc
  diameter: 431.8 mm    # 17 inch
  tip_width: 12.7 mm
  edge_radius: 3 mm
  flank_angle: 20 deg
  hub_width: 60 mm
  segments: 360
  friction: 0.1         # steel ring on granite: low (lubricated by fines)
  stiffness_ratio: 2    # x the rock's k_n: a rigid facet in Yade's convention; at 2 mm 1x gives the same forces (-3 +- 5 %), at 2.5 mm 11 % less thrust (docs/cutting.md, "Stops 39-40")
motion:
  type: rolling
  rolling: tied         # rotation tied to travel (rolling without slip); 'free' integrates it
  depth: 6 mm           # penetration
  speed: 2 m/s
  passes: 2
  spacing: 60 mm
time_step: {estimate: spectral, spectral_interval: 8}  # Lanczos estimate (steps 1.7x the element bound's) at every 8th list build (docs/cutting.md, "Stop 50")
output: {snapshots: 8, samples: 1000}
