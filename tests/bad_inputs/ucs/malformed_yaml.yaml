material: {k_n: [1, 
