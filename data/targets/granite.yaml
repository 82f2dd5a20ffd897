# A representative hard granite for the TBM disc-cutter case (cases/disc_granite). The seed
# paper's granite (Herrenknecht's linear cutting test) is not characterised in its text, so
# these are typical values of a fine-to-medium-grained granite, chosen, not measured: E 50 GPa,
# nu 0.25, UCS 150 MPa, Brazilian tensile strength 10 MPa, density 2650 kg/m^3.
rock: granite-representative
target: {E: 50 GPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
density: 2650 kg/m^3
# The four targets leave R_T/R_n free: this rock is out of the bonded-sphere model's reach
# (sigma_c/sigma_t at most about 5.9 against 15), and over R_T/R_n from 1 to 8 the closest
# point's strengths stay within one tolerance, so a free search lands where the packings' noise
# puts it. R_T is the bonds' shear strength, which cutting loads: it is held here, a choice of
# rock rather than a fit. A user who knows the granite's bond shear strength sets it here.
strength_ratio: 8
