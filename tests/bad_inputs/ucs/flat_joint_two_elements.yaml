material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: 2500 kg/m^3, flat_joint_elements: 2}
specimen: {packing: random, shape: cylinder, diameter: 20 mm, height: 40 mm, radius: 0.7 mm}
