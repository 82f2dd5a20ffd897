# rockdem calibrate: micro-parameters fitted to data/targets/sandstone_slit.yaml
rock: sandstone-sandvik-slit
status: unverified
material:
  k_n: 33768457.283322349 N/m
  k_T: 20383433.983635183 N/m
  R_n: 218.58916037685336 N
  R_T: 466.37262033256479 N
  friction: 1
  rolling_friction: 1
  density: 2500 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
specimen:
  radius: 0.0017857142857142859 m
  radius_ratio: 1.5
  resolution: 14  # particles across the specimen diameter, D/(2r)
  bond_gap: 0.80000000000000004
  slit_fraction: 0.69999999999999996  # bonded pairs installed as slit interfaces
  discs_per_packing: 6  # Brazilian discs per packing seed; sigma_t is their mean
  ucs: {shape: cylinder, diameter: 50 mm, height: 100 mm}
  brazilian: {shape: disc, diameter: 50 mm, height: 25 mm}
damping: {local: 0.69999999999999996, viscous: 0}
loading:
  dimensionless_rate: 0.0080000000000000002  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.79758143209352206 1/s
  brazilian_strain_rate: 1.5951628641870441 1/s
  approach_factor: 4
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
time_step: {safety: 0.90000000000000002}
dimensionless:
  k_T/k_n: 0.60362348841154212
  R_T/R_n: 2.1335578558814463
  R_n/(k_n r): 0.0036249784461280083  # breaking stretch of the result
  E r/k_n: 0.98834837848761703
  sigma_c r^2/R_n: 1.8676300155374947
  sigma_t r^2/R_n: 0.17361948197935276  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18665.922501768495 MPa, std: 185.41722948957451 MPa, n: 8, values: [18765.261699051509, 18562.724700436662, 18866.555833882256, 18945.952373394051, 18442.895206439287, 18452.850037462427, 18593.135235705107, 18698.004927776641]}
  nu: {mean: 0.23244816884753744, std: 0.0029504482556751708, n: 8, values: [0.22898791819988845, 0.23561941591252733, 0.22878882052015637, 0.23387015101344483, 0.23103068453380718, 0.23369670229990874, 0.23664999577719317, 0.23094166252337303]}
  sigma_c: {mean: 131.42363260614516 MPa, std: 2.5860940770701628 MPa, n: 8, values: [132.99146796449952, 130.2905073075394, 135.09253698617047, 132.99278959345693, 127.06603180290801, 132.71564623402853, 128.87639753752836, 131.36368342303007]}
  sigma_t: {mean: 11.664938564673108 MPa, std: 0.30609486300885008 MPa, n: 8, values: [11.526578610293628, 11.788784056060775, 11.417381228391337, 11.927303722777445, 12.211687313836833, 11.382881834108368, 11.335394685425035, 11.729497066491421]}
errors: {E: -0.0012882556571164328, nu: 0.0024481688475374297, sigma_c: 0.034831752804292737, sigma_t: -0.027921786277241067}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3, 4, 5, 6, 7, 8]
  achieved:
    E: {mean: 18690.000000000004 MPa, std: 174.81145872871227 MPa, n: 8, values: [18473.341484510922, 18895.598226518327, 18478.217285217452, 18711.138194636245, 18788.81935317285, 18692.03861948755, 18920.073877931183, 18560.772958525486]}
    nu: {mean: 0.23012222504483346, std: 0.0036625656486518896, n: 8, values: [0.2354253764736183, 0.22956584426038734, 0.23479828590810012, 0.23097011238338461, 0.22901873822806157, 0.22778627655532058, 0.22924387722943942, 0.22416928932035546]}
    sigma_c: {mean: 128.0252171043621 MPa, std: 5.1918707955161558 MPa, n: 8, values: [128.8210178971018, 131.56204028961344, 120.32105939235001, 121.30526167941917, 126.2286191107423, 128.32630783673329, 134.36034682679764, 133.27708380213903]}
    sigma_t: {mean: 11.901539217635943 MPa, std: 0.43062377436872024 MPa, n: 8, values: [11.982236812609774, 11.669793640636017, 11.893200221184683, 11.540635201957455, 11.51799910976867, 11.563462551958434, 12.328905671991668, 12.71608053098084]}
verification:
  seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008]
cost:
  elastic_probes: 56  # small-strain UCS, unbreakable bonds
  strength_probes: 32  # UCS + Brazilian to just past the peak
  verification_runs: 8  # full UCS + Brazilian
  full_runs: 40
  laboratory_tests: 336  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 0  # of those, simulated by this invocation
  read_from_journal: 96
  dem_seconds: 5435.8118322269984  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 0.010413407  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 757fea5
  date: 2026-12-19T04:38:41Z
  target_file: data/targets/sandstone_slit.yaml
  command: build/rockdem calibrate data/targets/sandstone_slit.yaml -o data/params/sandstone_slit.yaml --threads 2
  inputs:
    data/targets/sandstone_slit.yaml: 5e0119edcd30af98
  input_hash: 254460ba9217ca32  # FNV-1a 64 of the input files and the command line
