#pragma once
// The calibration driver: finds k_n, k_T, R_n, R_T at a given radius so that virtual UCS and
// Brazilian tests show the target E, nu, sigma_c, sigma_t (docs/calibration.md).
//
// It searches only the dimensionless space (s = k_T/k_n, q = R_T/R_n; Huang's analysis):
//  1. elastic-only probes at a few s give nu(s) and E r/k_n(s) (cheap: small strain, no
//     failure, no neighbour rebuilds);
//  2. strength probes (UCS and Brazilian to just past the peak) at that s give
//     sigma_c r^2/R_n(q) and sigma_t r^2/R_n(q);
//  3. Ceres fits smooth curves to the points; NLopt searches the bounded (s, q) box on them,
//     with k_n and R_n in closed form; Ceres then solves the joint weighted least-squares
//     problem of all four residuals; a strength probe at the proposal checks it and, if it
//     misses, joins the data for the next round;
//  4. the result is verified on fresh packings never used in fitting.
// Every DEM run is journaled; a rerun of the same calibration reuses them.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "calibrate/calibration_setup.hpp"
#include "calibrate/journal.hpp"
#include "calibrate/response_model.hpp"
#include "calibrate/target.hpp"

namespace rockdem::calibrate {

struct CalibrationOptions {
  CalibrationSetup setup;
  std::vector<std::uint64_t> fit_seeds{1, 2, 3};
  std::vector<std::uint64_t> verify_seeds{1001, 1002, 1003};
  /// The first N of fit_seeds, on which the elastic search and the two initial strength probes
  /// run; every strength round's proposal runs on all of fit_seeds, and its means over the
  /// screening packings against all of them correct the screening probes for the packing
  /// draw. 0 or fit_seeds.size(): no screening, every probe on every fitting packing [-].
  int screening_packings = 0;
  double stiffness_ratio_min = 0.02, stiffness_ratio_max = 1.0;  ///< bounds of s [-]
  /// Bounds of q = R_T/R_n [-]. Below 1 the strengths are steep in q and scatter more from
  /// packing to packing: a fit there (q = 0.28 in the round trip) met the fitting packings
  /// and missed fresh ones by 12 % in sigma_t, where q >= 1 met both.
  double strength_ratio_min = 1.0, strength_ratio_max = 8.0;
  int max_elastic_rounds = 4;   ///< elastic refinements after the initial three s values
  int max_strength_rounds = 4;  ///< strength probes after the initial two q values
  /// A proposal is accepted once its residuals on the fitting packings are within this
  /// fraction of the tolerance, leaving room for the scatter of fresh packings [-].
  double acceptance = 0.5;
  std::function<void(const std::string&)> progress;  ///< one line per event; may be empty
  std::string output_dir;  ///< verification tests' results and curves go here; empty: none
};

/// The options TARGET.yaml asks for: its specimen, model options, loading rate and packings,
/// with a 50 mm specimen at resolution 14 where it names neither radius nor resolution.
CalibrationOptions options_for(const CalibrationTarget& target);

/// The platen strain of the elastic-only tests, 40 % of the target's sigma_c / E: the strain
/// range that the full test's E window (10-50 % of the peak) spans [-].
double elastic_strain_for(const CalibrationTarget& target);

struct Statistic {
  double mean = 0, std = 0;  ///< sample mean and standard deviation
  int n = 0;
  std::vector<double> values;
};
Statistic statistic_of(const std::vector<double>& values);

/// One probe as it went into the fit (for reports): means over the fitting packings.
struct ProbeRecord {
  ProbeKind kind;
  DimensionlessMicro point;
  DimensionlessMacro mean;
  int round;
  double stretch;  ///< breaking stretch R_n / (k_n r) the probe ran at [-]
  int packings;    ///< fitting packings the probe ran on
  /// A strength probe on every fitting packing, when screening: its mean over the screening
  /// packings alone (the paired estimate of the screening set's draw).
  DimensionlessMacro screening_mean;
};

enum class CalibrationStatus { kCalibrated, kUnreachable, kUnverified };
const char* status_name(CalibrationStatus s);

/// The full tests' E and ν against elastic-only tests on the same packings
/// (calibrate/elastic_packings.hpp).
struct ElasticCarry {
  double modulus_factor = 1;  ///< mean full E over mean elastic E on the shared packings [-]
  double poisson_offset = 0;  ///< mean full ν minus mean elastic ν there [-]
};

struct Achieved {
  Statistic E, nu, sigma_c, sigma_t;  ///< [Pa], [-]
  Statistic sigma_1;  ///< the triaxial tests' peak axial stress [Pa]; n = 0 when none ran
  /// With elastic packings (CalibrationSetup::elastic_packings): the packings that E's and ν's
  /// values belong to, the full tests' first, and the carry from the full tests to them
  /// (calibrate/elastic_packings.hpp); no seeds: E and ν are the full tests' own.
  struct ElasticPackings : ElasticCarry {
    std::vector<std::uint64_t> seeds;
    /// The full tests' own E [Pa] and ν on the first packings, before the carry.
    std::vector<double> full_E, full_nu;
  } elastic;
};

/// Whether the means are within the target's tolerance (relative; nu absolute), the triaxial
/// target's sigma_1 included when there is one.
bool within_tolerance(const CalibrationTarget& target, const Achieved& achieved);

struct CalibrationOutcome {
  CalibrationStatus status = CalibrationStatus::kUnverified;
  MicroParameters micro;
  DimensionlessMicro point;
  DimensionlessMacro fit_response;  ///< mean over the fitting packings at `point`
  Achieved fitted;                  ///< on the fitting packings, with `micro`
  Achieved verified;                ///< on the verification packings
  /// Relative errors of the verified means (nu: absolute) [-].
  double error_E = 0, error_nu = 0, error_sigma_c = 0, error_sigma_t = 0;
  double error_sigma_1 = 0;        ///< of the triaxial target, relative; 0 when none [-]
  std::vector<std::string> unmet;  ///< human-readable, one per target missed
  std::string suggestion;          ///< the model option that would reach it
  /// Unreachable and R_T/R_n searched: the range of R_T/R_n whose fitted strengths stay
  /// within one tolerance of the closest point's (the targets do not choose within it) [-].
  double strength_ratio_family_min = 0, strength_ratio_family_max = 0;
  std::string undetermined;  ///< that range in words, empty when none
  std::vector<ProbeRecord> probes;
  ResponseCurve poisson{ResponseCurve::Form::kPoisson};
  ResponseCurve modulus{ResponseCurve::Form::kModulus};
  ResponseCurve compressive{ResponseCurve::Form::kStrength};
  ResponseCurve tensile{ResponseCurve::Form::kStrength};
  double stretch_reference = 0;  ///< beta_0 of the strength curves' z = ln(beta / beta_0) [-]
  double stretch = 0;            ///< R_n / (k_n r) of the result [-]
  double poisson_offset = 0;     ///< nu of full tests minus the elastic curve [-]
  double modulus_factor = 1;     ///< E of full tests over the elastic curve [-]
  /// Platen strain of the elastic packings' tests (CalibrationSetup::elastic_packing_strain);
  /// 0 when there were none [-].
  double elastic_packing_strain = 0;
  /// Screening: all-packing over screening-packing means of sigma_c and sigma_t, applied to
  /// the screening strength probes (CalibrationOptions::screening_packings) [-].
  double screening_factor_c = 1, screening_factor_t = 1;
  int elastic_runs = 0, strength_runs = 0, verify_runs = 0;  ///< UCS+Brazilian pairs count 1
  int laboratory_tests = 0;  ///< DEM tests the calibration used (journaled ones included)
  int simulated_tests = 0;   ///< of those, simulated in this invocation
  int journaled = 0;         ///< probes and verification runs read back from the journal
  double dem_seconds = 0;    ///< summed single-thread DEM time of all those tests [s]
};

/// Runs the calibration. `journal` holds and receives the finished runs.
CalibrationOutcome calibrate(const CalibrationTarget& target, const CalibrationOptions& options,
                             Journal& journal);

/// Verification alone: the full UCS and Brazilian tests with `micro` on each seed, and the
/// triaxial test when the setup has a confining stress; with an output folder, each test's
/// results and curves are written there as seedN_ucs.yaml etc. With more `elastic_seeds` than
/// seeds (`seeds` first, elastic_packings.hpp), E and ν are carried to elastic-only tests on
/// all of them.
Achieved verify(const CalibrationSetup& setup, const MicroParameters& micro,
                const std::vector<std::uint64_t>& seeds, Journal& journal, int* runs,
                double* seconds, const std::function<void(const std::string&)>& progress,
                const std::string& output_dir = "",
                const std::vector<std::uint64_t>& elastic_seeds = {});

/// The packings E and ν are measured on, fitting and verification side: the fitting seeds,
/// then further seeds avoiding the verification ones; the verification seeds, then further
/// seeds avoiding every fitting one; `setup.elastic_packings` on each side (or the full
/// seeds alone when that is not more).
struct ElasticSeeds {
  std::vector<std::uint64_t> fitting, verification;
};
ElasticSeeds elastic_seeds_for(const CalibrationSetup& setup,
                               const std::vector<std::uint64_t>& fit_seeds,
                               const std::vector<std::uint64_t>& verify_seeds);

}  // namespace rockdem::calibrate
