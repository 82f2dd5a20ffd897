# The seed paper's validation: a roadheader pick on a rotating arm cutting the calibrated
# Sandvik sandstone (Rojek et al., Fig. 8-10). The paper does not state the test conditions;
# those below are representative of laboratory rotary cutting with point-attack picks and are
# chosen, not taken from the paper: tip circle radius 0.2 m, 10 mm maximum depth of cut, tip
# speed 2 m/s, attack angle 50 deg, no tilt, an 80-deg carbide cone of 22 mm diameter with a
# 1 mm tip radius, tool-rock friction 0.3. See README.md next to this file.
rock:
  params: ../../data/params/sandstone.yaml   # calibrated by `rockdem calibrate` (make run)
  radius: 2.0 mm        # coarser than the calibration's 1.79 mm: Huang's scaling keeps E, nu, strengths
block: {length: 130 mm, width: 150 mm, height: 40 mm, seed: 1, fixed_layer: 2}  # held sides neutral from ~150 mm (docs/cutting.md, "Stop 14")
tool:
  type: pick
  cone_angle: 80 deg
  tip_radius: 1 mm
  insert_diameter: 22 mm
  insert_length: 10 mm
  shank_diameter: 45 mm
  shank_length: 40 mm
  friction: 0.3
motion:
  type: drum
  drum_radius: 0.2 m    # radius of the tip circle
  depth: 10 mm          # largest depth of the crescent-shaped groove
  speed: 2 m/s          # tip speed
  attack_angle: 50 deg
  tilt_angle: 0 deg
  steady_from: 0.35     # the deepest part of the groove
  steady_to: 0.65
time_step: {estimate: spectral, spectral_interval: 8}  # Lanczos estimate (steps 1.7x the element bound's) at every 8th list build (docs/cutting.md, "Stop 50")
output: {snapshots: 8, samples: 1000}
