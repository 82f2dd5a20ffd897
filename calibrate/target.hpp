#pragma once
// A calibration target (TARGET.yaml): the laboratory properties of a rock, and how closely
// the calibrated model must reproduce them.
#include <cstdint>
#include <string>
#include <vector>

#include "io/config_node.hpp"
#include "kernel/simulation_options.hpp"

namespace rockdem::calibrate {

struct TargetTolerance {
  double E = 0.02;        ///< relative [-]
  double nu = 0.01;       ///< absolute [-]
  double sigma_c = 0.03;  ///< relative [-]
  double sigma_t = 0.03;  ///< relative [-]
  /// Of the triaxial target's sigma_1, relative [-]: a confined strength is known less well.
  double sigma_1 = 0.05;
};

/// An optional fifth property: the peak axial stress of a triaxial test at one confining
/// stress (TARGET.yaml `triaxial: {sigma_3, sigma_1}` or `{sigma_3, hoek_brown_m}`). It is
/// verified on confined prisms of the verification packings; the fit does not search the
/// friction or rolling resistance that set it (docs/calibration.md, "Triaxial target").
struct TriaxialTarget {
  double sigma_3 = 0;       ///< confining stress [Pa]; 0: no triaxial target
  double sigma_1 = 0;       ///< peak axial stress at sigma_3 [Pa]
  double hoek_brown_m = 0;  ///< the m sigma_1 was derived from; 0 when sigma_1 was given [-]
  bool active() const { return sigma_3 > 0.0; }
};

/// Without `screening_packings`, a target with at least kScreeningFrom fitting seeds screens
/// on its first kScreeningDefault (docs/calibration.md, "Screening").
inline constexpr long kScreeningFrom = 8;
inline constexpr long kScreeningDefault = 4;

/// Without `elastic_packings` in TARGET.yaml, E and ν are measured on 16 packings a side: E
/// scatters 2.2-2.8 % a packing at 14 across, and a 2 % tolerance needs 10-16 packings a side
/// for two standard errors to fit (docs/calibration.md, "Elastic packings").
inline constexpr long kDefaultElasticPackings = 16;

/// The dimensionless loading rates a target (and `rockdem verify --rate`) may ask for [-]:
/// below, a test takes millions of steps; above, the strengths are those of a dynamic test.
inline constexpr double kMinDimensionlessRate = 1e-4;
inline constexpr double kMaxDimensionlessRate = 0.05;

struct CalibrationTarget {
  std::string rock;    ///< a name for reports
  std::string source;  ///< the file
  double E = 0;        ///< Young's modulus [Pa]
  double nu = 0;       ///< Poisson's ratio, (0, 0.5) [-]
  double sigma_c = 0;  ///< uniaxial compressive strength [Pa]
  double sigma_t = 0;  ///< tensile (Brazilian) strength [Pa]
  double density = 0;  ///< [kg/m^3]
  /// Mean particle radius [m]; 0: a 50 mm specimen diameter over 2 x resolution.
  double radius = 0;
  /// Particles across the specimen diameter, D / (2 r) [-]; 0: the default, 14.
  double resolution = 0;
  double radius_ratio = 1.5;  ///< r_max / r_min [-]
  double friction = 0.5;      ///< sphere-sphere friction after debonding [-]
  double bond_gap = 0.1;      ///< pairs bonded up to this gap x their mean radius, [0, 1] [-]
  /// Fraction of the bonded pairs installed as slit interfaces, [0, 1) [-]; 0: the seed
  /// paper's model (docs/calibration.md, "Slit interfaces").
  double slit_fraction = 0.0;
  double rolling_friction = 0.0;  ///< rolling resistance of broken and slit pairs, [0, 10] [-]
  /// Brazilian discs per packing seed, [1, 64] [-]: sigma_t of a packing is their mean
  /// (CalibrationSetup::discs_per_packing).
  int discs_per_packing = 1;
  /// Packings a side that E and ν are measured on, in [0, kMaxElasticPackings] [-]: beyond the
  /// seeds, elastic-only tests (CalibrationSetup::elastic_packings); 0: the seeds alone.
  int elastic_packings = kDefaultElasticPackings;
  /// Dimensionless loading rate of the strength probes and the verification, in
  /// [kMinDimensionlessRate, kMaxDimensionlessRate] [-] (CalibrationSetup::dimensionless_rate);
  /// 0: the default, 8e-3. The file's verification
  /// runs at it too, so the achieved values are those of tests at this rate
  /// (docs/calibration.md, "Loading rate").
  double dimensionless_rate = 0;
  /// time_step_estimate: "spectral" (default) or "element", the older bound
  /// (CalibrationSetup::time_step_estimate).
  kernel::TimeStepEstimate time_step_estimate = kernel::TimeStepEstimate::kSpectral;
  /// R_T / R_n held fixed, in [1, 8] [-]; 0: searched in [1, 8]. The four targets leave it
  /// nearly free when sigma_c/sigma_t is out of reach (docs/calibration.md, "The granite"),
  /// and it sets the bonds' shear strength, which cutting loads.
  double strength_ratio = 0;
  TriaxialTarget triaxial;
  TargetTolerance tolerance;
  std::vector<std::uint64_t> seeds{1, 2, 3};  ///< packings used for fitting
  /// The first N of `seeds`, in [1, number of seeds]: the elastic search and the two initial
  /// strength probes run on these only (CalibrationOptions::screening_packings); 0: all.
  /// Read from the file; without the key, kScreeningDefault from kScreeningFrom seeds on.
  int screening_packings = 0;
  /// Fresh packings the result is verified on (never one of `seeds`).
  std::vector<std::uint64_t> verification_seeds{1001, 1002, 1003};
};

/// Reads and validates TARGET.yaml; throws io::InputError naming file, key and range.
CalibrationTarget read_target(const io::ConfigNode& root);

}  // namespace rockdem::calibrate
