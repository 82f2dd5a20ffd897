# Shortened variants of cases/pick_sandstone and cases/disc_granite, replayed by
# tests/test_case_cutting.cpp: small blocks (~1,000-1,300 spheres), 2 m/s, shallow cuts, no
# snapshots; the disc runs on the sandstone so the test does not need the granite file.
# Tolerances are relative. Particle and bond counts must match exactly (deterministic
# packing); forces come from a cascade of bond failures, chaotic in floating-point details, so
# a kernel change that reorders arithmetic moves them by a few per cent: regenerate then.
# Regenerate after an intended change: ROCKDEM_REGENERATE=1 build/rockdem_tests --gtest_filter='CaseCutting.*'
pick_linear:
  config: cases/pick_sandstone/linear.yaml
  overrides: {block.length: 50 mm, block.width: 60 mm, block.height: 24 mm, motion.depth: 5 mm, motion.speed: 2 m/s, output.snapshots: 0, output.plot: false}
  tolerance: {particles: 0, bonds: 0, mean_cutting: 0.02, mean_normal: 0.02, broken_bonds: 0.02, damage_depth_p95: 0.05, deepest_tool_overlap: 0.25}
  expected: {particles: 1260, bonds: 4255, mean_cutting: 4527.7909590608333, mean_normal: 5154.7918095834148, broken_bonds: 594, damage_depth_p95: 0.01233054407624685, deepest_tool_overlap: 0.10580539501435424}
pick_drum:
  config: cases/pick_sandstone/pick.yaml
  overrides: {block.length: 50 mm, block.width: 60 mm, block.height: 24 mm, motion.drum_radius: 0.1 m, motion.depth: 5 mm, motion.speed: 2 m/s, motion.steady_from: 0.3, motion.steady_to: 0.7, output.snapshots: 0, output.plot: false}
  tolerance: {particles: 0, bonds: 0, mean_cutting: 0.02, mean_normal: 0.02, broken_bonds: 0.02}
  expected: {particles: 1260, bonds: 4255, mean_cutting: 3160.8544605272136, mean_normal: 1770.3071689434641, broken_bonds: 612}
disc_rolling:
  config: cases/disc_granite/disc.yaml
  overrides: {rock.params: ../../data/params/sandstone.yaml, rock.radius: 2 mm, block.length: 60 mm, block.width: 60 mm, block.height: 24 mm, tool.diameter: 150 mm, tool.hub_width: 30 mm, tool.segments: 120, motion.depth: 4 mm, motion.passes: 1, output.snapshots: 0, output.plot: false}
  tolerance: {particles: 0, bonds: 0, mean_cutting: 0.02, mean_normal: 0.02, broken_bonds: 0.02, deepest_tool_overlap: 0.25}
  expected: {particles: 1512, bonds: 5175, mean_cutting: 10613.618340231937, mean_normal: 41008.565274891611, broken_bonds: 1288, deepest_tool_overlap: 0.12661925013890768}
