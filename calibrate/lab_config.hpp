#pragma once
// Configuration of a virtual laboratory test (UCS, Brazilian or triaxial), read from YAML with
// units.
// Every key, its unit, default and range is listed in docs/configuration.md.
#include <cstdint>
#include <string>

#include "calibrate/packing.hpp"
#include "io/config_node.hpp"
#include "kernel/simulation_options.hpp"

namespace rockdem::calibrate {

/// The slit fraction every input accepts (`specimen.slit_fraction`, TARGET.yaml
/// `slit_fraction`, `rock.slit_fraction`), [0, 1) [-]: at 1 no pair would stay bonded, a rock
/// without cohesion, which no calibration or cut can use.
inline io::Range slit_fraction_range() { return {0.0, 1.0, false, true}; }

/// The largest packing seed any input accepts (`specimen.seed`, TARGET.yaml `seeds`, ...) [-].
inline constexpr long kMaxPackingSeed = 1L << 40;

enum class LabTest { kUcs, kBrazilian, kTriaxial };

/// The test's name in inputs, outputs and progress lines: ucs, brazilian, triaxial.
const char* lab_test_name(LabTest test);

struct MaterialConfig {
  double k_n = 0;         ///< bond/contact normal stiffness [N/m]
  double k_T = 0;         ///< bond/contact tangential stiffness [N/m]
  double R_n = 0;         ///< bond tensile strength [N]
  double R_T = 0;         ///< bond shear strength [N]
  double friction = 0.5;  ///< sphere-sphere Coulomb coefficient after debonding [-]
  double density = 0;     ///< particle density [kg/m^3]
  /// Rolling friction of sphere-sphere contacts after debonding [-]; 0: off (the seed
  /// paper's model).
  double rolling_friction = 0.0;
  /// Elements of each flat-joint interface, 0 (point bonds, default) or [3, 8] [-].
  int flat_joint_elements = 0;
  /// Flat-joint interface radius over the smaller sphere radius of the pair, (0, 1] [-].
  double flat_joint_radius = 1.0;
  /// Bond shear strength grows by this times the compressive normal force [-]; 0: off.
  double bond_shear_friction = 0.0;
};

enum class PackingKind { kRandom, kSimpleCubic, kFile };

enum class ParticleOrder { kCellSlabs, kMorton, kShuffled };

struct SpecimenConfig {
  PackingKind packing = PackingKind::kRandom;
  std::string file;           ///< packing: file, 'x y z r' rows [m]
  Container container;        ///< physical dimensions [m]
  double radius = 0;          ///< mean particle radius [m]
  double radius_ratio = 1.5;  ///< r_max / r_min [-]
  std::uint64_t seed = 1;
  double bond_gap = 0.1;  ///< bond pairs whose gap <= bond_gap x mean pair radius [-]
  /// Fraction of those pairs left unbonded as slit interfaces (kernel::Simulation::slit_bonds;
  /// docs/calibration.md "Slit interfaces"), drawn from the seed; 0, every pair bonded [-].
  double slit_fraction = 0.0;
  double solid_fraction = 0.61;  ///< target 1 - porosity of random packings [-]
  /// Brazilian test only: length 2a of a central straight-through notch along the loading
  /// diameter, cut by releasing the bonds across it (calibrate/lab_notch.hpp) [m]; 0: none.
  double notch_length = 0.0;
  /// Memory order of the spheres (`specimen.order`): `spatial` (default) sorts them by cells
  /// in slabs (z, then y, then x) so that neighbours sit close in memory; `morton` along a
  /// Z-order curve of the same cells; `shuffled` (seeded) is the worst case, which only
  /// benchmarks use to measure what the ordering is worth.
  ParticleOrder order = ParticleOrder::kCellSlabs;
};

/// When the platens' speed is set and the end of the fast approach looked for
/// (`loading.control`).
enum class LoadingControl {
  /// 50 times per speed ramp (a fixed fraction of the loading's own time scale), so the
  /// loading, and every result, are the same whatever output.samples asks for. The default.
  kRamp,
  /// At each output sample, as every test did before stop 43: a coarser sampling ran the fast
  /// approach on past the first break and changed each packing's peak by a few per cent. Kept
  /// so that parameter files calibrated that way (those without loading.control) verify as
  /// they were made.
  kOutputSamples,
};
const char* loading_control_name(LoadingControl control);

struct LoadingConfig {
  double strain_rate = 0;      ///< platen closure speed / specimen length [1/s]
  double max_strain = 0;       ///< stop at this platen strain [-]
  double stop_fraction = 0.7;  ///< stop once past the peak and below this fraction of it [-]
  /// Until the first bond breaks the platens close this many times faster: the elastic
  /// branch does not depend on the rate, damage does [-]; 1 disables.
  double approach_factor = 1.0;
  LoadingControl control = LoadingControl::kRamp;
  double platen_friction = 0.0;  ///< sphere-platen Coulomb coefficient [-]
  double platen_stiffness = 0;   ///< sphere-platen normal stiffness [N/m]; default k_n
  double fit_low = 0.1;          ///< E and nu are fitted between these fractions of the peak
  double fit_high = 0.5;
  /// Triaxial test only: the lateral stress the four side walls hold, sigma_3 [Pa] (>= 0).
  double confining_stress = 0.0;
  /// Triaxial test only: fraction of the force gap each side wall's servo closes per step
  /// (kernel::WallServo::gain), (0, 1) [-].
  double servo_gain = 0.5;
};

struct OutputConfig {
  bool snapshot = true;  ///< HDF5 + XDMF particle states at the peak and at the end
  bool plot = true;      ///< PNG plots of the curves
  int samples = 2000;    ///< approximate number of curve points
};

struct LabConfig {
  std::string source;       ///< the YAML file
  std::string params_file;  ///< the calibrated PARAMS.yaml it takes its rock from, if any
  LabTest test = LabTest::kUcs;
  MaterialConfig material;
  SpecimenConfig specimen;
  LoadingConfig loading;
  kernel::SimulationOptions kernel;  ///< damping, time step, skin; material copied in
  OutputConfig output;
};

/// What a calibrated PARAMS.yaml fixes for a laboratory test of its rock (a lab config's
/// `params:` key). The config's own specimen, loading, damping and time-step keys override it.
struct CalibratedRock {
  MaterialConfig material;
  double radius = 0;          ///< the calibrated mean radius [m]
  double radius_ratio = 1.5;  ///< [-]
  double bond_gap = 0.1;      ///< [-]
  double slit_fraction = 0;   ///< [-]
  double local_damping = 0.7;
  double time_step_safety = 0.9;
  /// time_step.estimate; a file without it was calibrated with the element bound.
  kernel::TimeStepEstimate time_step_estimate = kernel::TimeStepEstimate::kElement;
  /// loading.dimensionless_rate: strain rate x L x sqrt(density r / k_n) x k_n r / R_n [-];
  /// 0 when the file has none. The strain rate at another length L follows from it.
  double dimensionless_rate = 0;
  double approach_factor = 1;  ///< [-]
  /// How the file's calibration controlled its tests: output_samples when the file predates
  /// loading.control (stop 43).
  LoadingControl control = LoadingControl::kOutputSamples;
  /// The strain rate [1/s] that keeps the calibration's dimensionless rate for a specimen of
  /// loaded length [m] and mean radius [m].
  double strain_rate(double length, double r) const;
};

/// Reads the rock of a PARAMS.yaml written by `rockdem calibrate`.
CalibratedRock read_calibrated_rock(const std::string& file);

/// Reads `control` of a loading mapping ("ramp" or "output_samples"), `fallback` when absent.
LoadingControl read_loading_control(const io::ConfigNode& loading, LoadingControl fallback);

/// Reads `estimate` of a time_step mapping ("element", "pair" or "spectral"), `fallback` when
/// absent.
kernel::TimeStepEstimate read_time_step_estimate(const io::ConfigNode& time_step,
                                                 kernel::TimeStepEstimate fallback);

/// Reads a `material:` mapping (k_n, k_T, R_n, R_T, friction, density, options).
MaterialConfig read_material(const io::ConfigNode& m);

/// The material at another mean radius by Huang's scaling: k_n, k_T scale with r, R_n, R_T
/// with r^2, so E, nu, sigma_c and sigma_t are unchanged (docs/scaling.md). Huang's groups
/// say nothing of the fracture toughness; docs/scaling.md measures it against the radius.
MaterialConfig rescale_material(const MaterialConfig& m, double from_radius, double to_radius);

/// Reads and validates everything; throws io::InputError naming file, key and range.
LabConfig read_lab_config(const io::ConfigNode& root, LabTest test);

/// Builds kernel options from the material and the damping/time-step settings.
kernel::SimulationOptions kernel_options(const LabConfig& c);

}  // namespace rockdem::calibrate
