# Shortened variants of cases/pick_sandstone and cases/disc_granite, replayed by
# tests/test_case_cutting.cpp: small blocks (~1,000-1,300 spheres), 2 m/s, shallow cuts, no
# snapshots; the disc runs on the sandstone so the test does not need the granite file. All three
# step at the cases' spectral estimate since stop 49 (docs/cutting.md, "Stop 49").
# Tolerances are relative. Particle and bond counts must match exactly (deterministic
# packing); forces come from a cascade of bond failures, chaotic in floating-point details, so
# a kernel change that reorders arithmetic moves them by a few per cent: regenerate then.
# Regenerate after an intended change: ROCKDEM_REGENERATE=1 build/rockdem_tests --gtest_filter='CaseCutting.*'
pick_linear:
  config: cases/pick_sandstone/linear.yaml
  overrides: {block.length: 50 mm, block.width: 60 mm, block.height: 24 mm, motion.depth: 5 mm, motion.speed: 2 m/s, output.snapshots: 0, output.plot: false}
  tolerance: {particles: 0, bonds: 0, mean_cutting: 0.02, mean_normal: 0.02, broken_bonds: 0.02, damage_depth_p95: 0.05, deepest_tool_overlap: 0.25}
  expected: {particles: 1260, bonds: 4255, mean_cutting: 6575.8100264893255, mean_normal: 8558.2893944937496, broken_bonds: 768, damage_depth_p95: 0.013688732024293259, deepest_tool_overlap: 0.14778121612305761}
pick_drum:
  config: cases/pick_sandstone/pick.yaml
  overrides: {block.length: 50 mm, block.width: 60 mm, block.height: 24 mm, motion.drum_radius: 0.1 m, motion.depth: 5 mm, motion.speed: 2 m/s, motion.steady_from: 0.3, motion.steady_to: 0.7, output.snapshots: 0, output.plot: false}
  tolerance: {particles: 0, bonds: 0, mean_cutting: 0.02, mean_normal: 0.02, broken_bonds: 0.02}
  expected: {particles: 1260, bonds: 4255, mean_cutting: 4253.199796339195, mean_normal: 3430.0971730485976, broken_bonds: 609}
disc_rolling:
  config: cases/disc_granite/disc.yaml
  overrides: {rock.params: ../../data/params/sandstone.yaml, rock.radius: 2 mm, block.length: 60 mm, block.width: 60 mm, block.height: 24 mm, tool.diameter: 150 mm, tool.hub_width: 30 mm, tool.segments: 120, motion.depth: 4 mm, motion.passes: 1, output.snapshots: 0, output.plot: false}
  tolerance: {particles: 0, bonds: 0, mean_cutting: 0.02, mean_normal: 0.02, broken_bonds: 0.02, deepest_tool_overlap: 0.25}
  expected: {particles: 1512, bonds: 5175, mean_cutting: 11532.902121787651, mean_normal: 44034.068850888987, broken_bonds: 1299, deepest_tool_overlap: 0.13058456689607265}
