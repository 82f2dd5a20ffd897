# The bad-input corpus: every file here must make rockdem exit with code 2, print one error
# line that names the file and contains `expect`, and write nothing. `kind` says how the file
# is given to rockdem (tests/test_bad_inputs.cpp):
#   ucs, brazilian: rockdem ucs|brazilian FILE -o OUT     target: rockdem calibrate FILE -o OUT
#   params: rockdem verify FILE -o OUT                    cut: rockdem cut FILE -o OUT
#   packing: a UCS config with `packing: file, file: FILE` (rockdem ucs)
#   stl: a cutting case with `tool: {type: stl, file: FILE}` (rockdem cut)
# Add a case: put the file in its kind's folder and a line here.
- {kind: ucs, file: ucs/unknown_key.yaml, expect: "did you mean 'k_T'"}
- {kind: ucs, file: ucs/unknown_section.yaml, expect: "did you mean 'loading'"}
- {kind: ucs, file: ucs/missing_key.yaml, expect: "'material.R_n': is missing"}
- {kind: ucs, file: ucs/missing_section.yaml, expect: "'material'"}
- {kind: ucs, file: ucs/wrong_unit.yaml, expect: "is a length (m), expected a force (N)"}
- {kind: ucs, file: ucs/unknown_unit.yaml, expect: "furlongs"}
- {kind: ucs, file: ucs/not_a_number.yaml, expect: "'lots' is not a number"}
- {kind: ucs, file: ucs/nan.yaml, expect: "not a finite number"}
- {kind: ucs, file: ucs/infinity.yaml, expect: "not a finite number"}
- {kind: ucs, file: ucs/overflow.yaml, expect: "'1e999 N/m' is not a finite number"}
- {kind: ucs, file: ucs/negative_stiffness.yaml, expect: "outside the allowed range (0, inf)"}
- {kind: ucs, file: ucs/negative_friction.yaml, expect: "'material.friction'"}
- {kind: ucs, file: ucs/zero_density.yaml, expect: "'material.density'"}
- {kind: ucs, file: ucs/radius_too_large.yaml, expect: "fewer than 4 particles"}
- {kind: ucs, file: ucs/too_many_particles.yaml, expect: "more than this machine's memory"}
- {kind: ucs, file: ucs/bad_shape.yaml, expect: "not one of cylinder | disc | prism | box"}
- {kind: ucs, file: ucs/missing_packing_file.yaml, expect: "not found"}
- {kind: ucs, file: ucs/malformed_yaml.yaml, expect: "malformed YAML"}
- {kind: ucs, file: ucs/truncated.yaml, expect: "malformed YAML"}
- {kind: ucs, file: ucs/binary.yaml, expect: "binary data"}
- {kind: ucs, file: ucs/empty.yaml, expect: "the file is empty"}
- {kind: ucs, file: ucs/comments_only.yaml, expect: "the file is empty"}
- {kind: ucs, file: ucs/not_a_mapping.yaml, expect: "must be a mapping"}
- {kind: ucs, file: ucs/section_not_a_mapping.yaml, expect: "must be a mapping"}
- {kind: ucs, file: ucs/list_as_value.yaml, expect: "must be a single value"}
- {kind: ucs, file: ucs/key_is_a_list.yaml, expect: "keys must be plain names"}
- {kind: ucs, file: ucs/bad_seed.yaml, expect: "'specimen.seed'"}
- {kind: ucs, file: ucs/huge_integer.yaml, expect: "'specimen.seed'"}
- {kind: brazilian, file: brazilian/unknown_key.yaml, expect: "did you mean 'height'"}
- {kind: brazilian, file: brazilian/negative_height.yaml, expect: "'specimen.height'"}
- {kind: brazilian, file: brazilian/wrong_dimension.yaml, expect: "expected a length"}
- {kind: target, file: target/nu_too_large.yaml, expect: "(0, 0.5)"}
- {kind: target, file: target/nu_zero.yaml, expect: "(0, 0.5)"}
- {kind: target, file: target/negative_modulus.yaml, expect: "'target.E'"}
- {kind: target, file: target/missing_target.yaml, expect: "'target.sigma_t': is missing"}
- {kind: target, file: target/unknown_target.yaml, expect: "did you mean 'sigma_c'"}
- {kind: target, file: target/wrong_dimension.yaml, expect: "expected a pressure"}
- {kind: target, file: target/resolution_too_low.yaml, expect: "'resolution'"}
- {kind: target, file: target/nan_strength.yaml, expect: "not a finite number"}
- {kind: target, file: target/empty.yaml, expect: "the file is empty"}
- {kind: params, file: params/unknown_top_key.yaml, expect: "unknown key"}
- {kind: params, file: params/unknown_material_key.yaml, expect: "unknown key; did you mean 'friction'"}
- {kind: params, file: params/negative_stiffness.yaml, expect: "'material.k_n'"}
- {kind: params, file: params/bad_status.yaml, expect: "'perfect' is not one of calibrated | unreachable | unverified"}
- {kind: params, file: params/missing_target.yaml, expect: "'target': is missing"}
- {kind: params, file: params/truncated.yaml, expect: ""}
- {kind: params, file: params/seed_list_bad.yaml, expect: "'verification.seeds'"}
- {kind: cut, file: cut/unknown_tool_key.yaml, expect: "did you mean 'cone_angle'"}
- {kind: cut, file: cut/bad_motion.yaml, expect: "'zigzag' is not one of"}
- {kind: cut, file: cut/negative_depth.yaml, expect: "'motion.depth'"}
- {kind: cut, file: cut/both_rock_sources.yaml, expect: "give exactly one of"}
- {kind: cut, file: cut/params_not_found.yaml, expect: "not found"}
- {kind: cut, file: cut/stl_not_found.yaml, expect: "not found"}
- {kind: cut, file: cut/too_many_particles.yaml, expect: "memory"}
- {kind: cut, file: cut/infinite_speed.yaml, expect: "not a finite number"}
- {kind: cut, file: cut/radius_too_large.yaml, expect: "must be at least 10 particle radii"}
- {kind: packing, file: packing/not_a_number.txt, expect: "line 2"}
- {kind: packing, file: packing/nan.txt, expect: "not a finite number"}
- {kind: packing, file: packing/negative_radius.txt, expect: "must be > 0"}
- {kind: packing, file: packing/three_columns.txt, expect: "expected 4 numbers"}
- {kind: packing, file: packing/binary.txt, expect: "binary data"}
- {kind: packing, file: packing/empty.txt, expect: "fewer than 2 spheres"}
- {kind: packing, file: packing/one_sphere.txt, expect: "fewer than 2 spheres"}
- {kind: stl, file: stl/open_mesh.stl, expect: "not a closed tool surface"}
- {kind: stl, file: stl/truncated_ascii.stl, expect: "unexpected 'vert'"}
- {kind: stl, file: stl/truncated_at_line.stl, expect: "truncated ASCII STL"}
- {kind: stl, file: stl/truncated_binary.stl, expect: "truncated or not an STL file"}
- {kind: stl, file: stl/not_a_number.stl, expect: "'one' is not a number"}
- {kind: stl, file: stl/infinite_vertex.stl, expect: "not a finite number"}
- {kind: stl, file: stl/quad_facet.stl, expect: "STL facets are triangles"}
- {kind: stl, file: stl/empty.stl, expect: "the STL file is empty"}
- {kind: stl, file: stl/garbage.stl, expect: "not an STL file"}
