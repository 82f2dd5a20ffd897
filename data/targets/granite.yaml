# A representative hard granite for the TBM disc-cutter case (cases/disc_granite). The seed
# paper's granite (Herrenknecht's linear cutting test) is not characterised in its text, so
# these are typical values of a fine-to-medium-grained granite, chosen, not measured: E 50 GPa,
# nu 0.25, UCS 150 MPa, Brazilian tensile strength 10 MPa, density 2650 kg/m^3.
rock: granite-representative
target: {E: 50 GPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
density: 2650 kg/m^3
# The four targets leave R_T/R_n free: this rock is out of the plain model's reach
# (sigma_c/sigma_t at most about 5.6 against 15), and from 1 to 8 the closest point's strengths
# stay within one tolerance. The search's choice inside that range was the packings' noise: 8
# until stop 50, 1 with the defaults of stop 51. The disc case's forces are 12-20 % lower at 1
# (docs/cutting.md, "Stop 51"), so the value is held where the case's figures since stop 37
# were measured. It is a choice of rock, not a fit: a user who knows the granite's bond shear
# strength sets it here.
strength_ratio: 8
