#pragma once
// Everything about the virtual specimens and their loading that a calibration holds fixed,
// and the laboratory configurations it derives for one dimensionless point. The same setup is
// written into PARAMS.yaml, so `rockdem verify` runs exactly the tests that were fitted.
#include <cstdint>
#include <string>
#include <vector>

#include "calibrate/lab_config.hpp"
#include "calibrate/scaling.hpp"

namespace rockdem::calibrate {

/// The most packings a side that E and ν may be measured on (CalibrationSetup::elastic_packings).
inline constexpr int kMaxElasticPackings = 256;

struct CalibrationSetup {
  double radius = 0;          ///< mean particle radius [m]
  double resolution = 14;     ///< particles across the specimen diameter, D / (2 r) [-]
  double radius_ratio = 1.5;  ///< r_max / r_min [-]
  double density = 0;         ///< [kg/m^3]
  double bond_gap = 0.1;      ///< bonding gap tolerance, x mean pair radius [-]
  /// Fraction of the bonded pairs installed as slit interfaces [-] (docs/calibration.md,
  /// "Slit interfaces"); 0: every pair bonded, the seed paper's model.
  double slit_fraction = 0.0;
  double rolling_friction = 0.0;  ///< rolling resistance coefficient of broken/slit pairs [-]
  /// Brazilian discs per packing seed, in [1, 64] [-]: a strength probe or verification on
  /// seed s runs one UCS (packing s) and this many discs (packings disc_seed(s, k)), and its
  /// sigma_t is their mean. A rock whose tensile strength scatters far more than its other
  /// properties (the slit interfaces: ~12 % a disc against ~4 % for sigma_c) needs it, and a
  /// disc costs a ninth of a UCS test (docs/calibration.md, "Slit interfaces").
  int discs_per_packing = 1;
  /// Packings E and ν are measured on, fitting and verification side each, in [0, 256] [-]:
  /// the full runs' packings and, beyond them, elastic-only tests (a fifth to a third of a full
  /// run) that the full tests' E and ν are carried to (calibrate/elastic_packings.hpp). E scatters
  /// 2.2-2.8 % a packing at 14 across, so a 2 % tolerance needs 10-16 packings a side; 0, or no
  /// more than the seeds: the full runs alone.
  int elastic_packings = 0;
  double local_damping = 0.7;  ///< Cundall local damping [-]
  double time_step_safety = 0.9;
  /// How the runs estimate the critical step. New calibrations use the Lanczos estimate of
  /// omega_max (1.6-1.7x the element bound's step on the calibration's specimens); a
  /// PARAMS.yaml without time_step.estimate was made, and is verified, with kElement.
  kernel::TimeStepEstimate time_step_estimate = kernel::TimeStepEstimate::kSpectral;
  /// Loading rate in dimensionless form, eps_dot H sqrt(rho r / k_n) / (R_n / (k_n r)) [-]:
  /// the platen speed against the sound speed of the lattice, per bond breaking stretch.
  /// Held fixed, a test with other k_n, R_n or density is the same motion with displacements
  /// scaled by R_n / (k_n r) (exact but for the geometric nonlinearity of strains ~1e-3), so
  /// the dimensionless responses of probe runs are those of the final parameters. 8e-3 is
  /// chosen from the rate studies (docs/performance.md): at resolution 10 within a single
  /// run's scatter of a run at an eighth of the rate; at the calibration's resolution 14, on
  /// the sandstone's three verification packings, means within 0.1 % (E), 0.0001 (nu) and
  /// 1.7 % (strengths) of 2e-3, at a third of its wall time and half that of 4e-3.
  double dimensionless_rate = 8e-3;
  /// Dimensionless rate of the elastic-only probes [-]. They never break a bond, so they run
  /// at approach_factor x this rate from start to end: at 8e-3 (3.2e-2 in effect) a small
  /// specimen's E came out 2 % low and nu 0.007 high against its full test; at 4e-3 within
  /// 0.3 % and 0.002 (tests/test_skips.cpp). They are a tenth of a full test's steps.
  double elastic_rate = 4e-3;
  double approach_factor = 4.0;  ///< faster closure until the first bond breaks [-]
  /// New calibrations control the platens on the ramp's time scale; a PARAMS.yaml without
  /// loading.control was calibrated, and is verified, with the older output_samples.
  LoadingControl control = LoadingControl::kRamp;
  /// Strength runs stop once below this fraction of the peak (as the lab tests' default: a
  /// higher one stops small Brazilian discs at a local drop before the true peak) [-].
  double stop_fraction = 0.7;
  /// Platen strain of the elastic-only runs [-]; 0: 40 % of the target's sigma_c / E, the
  /// strain range that the E window (10-50 % of the peak) of the full test spans.
  double elastic_strain = 0.0;
  /// Platen strain of the elastic packings' tests, which carry the full tests' E and nu to
  /// elastic_packings a side [-]: 40 % of the fit's own sigma_c / E (its full runs'), so that
  /// their window spans the full test's E window even where the achieved sigma_c is far from
  /// the target's. Set by the fit and kept in PARAMS.yaml; 0 (files before stop 45): the
  /// search's elastic_strain.
  double elastic_packing_strain = 0.0;
  /// Confining stress of the verification's triaxial test [Pa]; 0: none. With a triaxial
  /// target, each verification packing also runs as a prism (the UCS cylinder's diameter as
  /// width, its height) confined at this stress (TriaxialTarget).
  double confining_stress = 0.0;
  /// The triaxial test stops once below this fraction of its peak [-]. A confined specimen
  /// softens slowly after its peak; at 0.7 a confined slit prism ran on to 3-5 % strain.
  double triaxial_stop_fraction = 0.9;

  double diameter() const { return 2.0 * radius * resolution; }  ///< UCS and Brazilian [m]
  /// Laboratory tests of one strength probe or verification run: the UCS and its discs.
  int tests_per_full_run() const { return 1 + discs_per_packing; }
  /// Laboratory tests of one verification run: a full run and the triaxial test, if any.
  int tests_per_verification() const { return tests_per_full_run() + (confining_stress > 0.0); }
  double ucs_height() const { return 2.0 * diameter(); }
  double disc_thickness() const { return 0.5 * diameter(); }
  /// The strain rate [1/s] of a test of length `length` [m] with normal stiffness k_n [N/m]
  /// and bond strength R_n [N], at the dimensionless rate `rate` (default: dimensionless_rate).
  double strain_rate(double k_n, double R_n, double length) const {
    return strain_rate(k_n, R_n, length, dimensionless_rate);
  }
  double strain_rate(double k_n, double R_n, double length, double rate) const;
};

/// The packing seed of Brazilian disc k (0-based) of packing seed `seed`: the packing itself
/// for k = 0, so that one disc per packing is the plain calibration; seed + k x 10^9 beyond.
inline std::uint64_t disc_seed(std::uint64_t seed, int k) {
  return seed + static_cast<std::uint64_t>(k) * 1'000'000'000ULL;
}

/// A description of the first seed whose last disc's packing lies beyond kMaxPackingSeed
/// ("seed 7 with discs_per_packing 2 gives disc packing ..., outside [0, ...]"), or an empty
/// string when every disc of every seed is a valid packing seed.
std::string disc_packing_out_of_range(const std::vector<std::uint64_t>& seeds,
                                      int discs_per_packing);

/// A description of the first packing that a verification seed's discs share with a fitting
/// seed's discs ("disc 1 of seed 7 is packing ..., also disc 0 of fitting seed ..."), or an
/// empty string when the verification packings are all fresh.
std::string shared_packing(const std::vector<std::uint64_t>& fit_seeds,
                           const std::vector<std::uint64_t>& verify_seeds, int discs_per_packing);

/// Which runs a laboratory configuration is for.
enum class ProbeKind {
  kElastic,   ///< UCS with unbreakable bonds to a small strain: E and nu only
  kStrength,  ///< UCS and Brazilian to just past the peak: all four properties
  kVerify,    ///< the full tests with the final parameters, as a user would run them
};

/// `s` with elastic_strain set to elastic_packing_strain, where that is set: the setup of the
/// elastic packings' tests.
CalibrationSetup elastic_packing_setup(const CalibrationSetup& s);

/// The dimensionless loading rate of the runs of one kind [-].
inline double rate_for(const CalibrationSetup& s, ProbeKind kind) {
  return kind == ProbeKind::kElastic ? s.elastic_rate : s.dimensionless_rate;
}

/// The UCS, Brazilian or (verification only) triaxial configuration for micro-parameters `micro` on
/// packing `seed`.
LabConfig lab_config_for(const CalibrationSetup& setup, const MicroParameters& micro,
                         std::uint64_t seed, LabTest test, ProbeKind kind);

}  // namespace rockdem::calibrate
