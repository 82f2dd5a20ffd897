rock: test-rock
target: {E: 18690 MPa, nu: 0.23, sigma_c: 127 MPa, sigma_t: 12 MPa}
density: 2500 kg/m^3
time_step_estimate: exact
