#pragma once
// What a virtual laboratory test returns (a Ceres-style summary of the run).
#include <limits>
#include <string>
#include <vector>

#include "calibrate/lab_config.hpp"
#include "calibrate/packing.hpp"
#include "kernel/particles.hpp"
#include "kernel/simulation.hpp"

namespace rockdem::calibrate {

struct LabSample {
  double time;            ///< [s]
  double platen_strain;   ///< platen closure / specimen length [-]
  double axial_strain;    ///< from particle displacements in the gauge region (UCS) [-]
  double lateral_strain;  ///< radial, from particles in the gauge region (UCS) [-]
  double stress;          ///< platen force / loaded area (UCS), 2F/(pi D t) (Brazilian), or the
                          ///< deviator sigma_1 - sigma_3 (triaxial) [Pa]
  double force;           ///< mean of the two platen reactions [N]
  int tensile_breaks;     ///< cumulative
  int shear_breaks;       ///< cumulative
};

struct LabResult {
  LabTest test = LabTest::kUcs;
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double E = kNaN;         ///< Young's modulus [Pa] (UCS)
  double nu = kNaN;        ///< Poisson's ratio [-] (UCS)
  double E_platen = kNaN;  ///< modulus from platen strain, bedding included [Pa] (UCS)
  double sigma_c = kNaN;   ///< peak axial stress [Pa] (UCS)
  double sigma_t = kNaN;   ///< 2 F_peak / (pi D t) [Pa] (Brazilian)
  double sigma_1 = kNaN;   ///< peak axial stress under confinement [Pa] (triaxial)
  double sigma_3 = kNaN;   ///< confining stress the side walls hold [Pa] (triaxial)
  double lateral_stress_at_peak = kNaN;  ///< side walls' mean stress at the peak [Pa] (triaxial)
  double consolidation_strain = kNaN;    ///< platen strain of the isotropic stage [-] (triaxial)
  long consolidation_steps = 0;          ///< steps of the isotropic stage (triaxial)
  double loaded_section = kNaN;  ///< section sigma_1 divides by: between the walls (triaxial) [m^2]
  double peak_force = 0;         ///< [N]
  double peak_strain = 0;        ///< platen strain at the peak [-]
  std::size_t peak_index = 0;
  std::size_t fit_first = 0, fit_last = 0;  ///< samples used for E and nu

  int particles = 0, bonds = 0;
  int slit_bonds = 0;          ///< of `bonds`, left unbonded as slit interfaces [-]
  double coordination = 0;     ///< bonds per particle x 2 [-]
  double residual_stress = 0;  ///< mean stress of the packing's overlaps if unbonded [Pa]
  long steps = 0;
  int rebuilds = 0;
  kernel::EnergyBudget energy;     ///< at the end of the test [J]
  double dt = 0, dt_critical = 0;  ///< [s]
  double wall_seconds = 0;         ///< time stepping only [s]
  double setup_seconds = 0;        ///< packing, bonding [s]
  std::string stop_reason;
  int escaped = 0;                    ///< fragments frozen after leaving the domain
  double approach_end_strain = kNaN;  ///< platen strain where the fast approach ended [-]

  /// Brazilian: mean distance from the disc axis of the first tenth of the pre-peak breaks,
  /// over R (a uniform spread over the disc gives 2/3).
  double first_breaks_radius = kNaN;
  double first_breaks_central_fraction = kNaN;    ///< share of that first tenth within R/2
  double prepeak_breaks_central_fraction = kNaN;  ///< share of pre-peak breaks within R/2
  ///< (a uniform spread over the disc puts 0.25 within R/2)
  /// Brazilian: the failure started at the centre (prepeak_breaks_central_fraction at least
  /// kCentreSplitShare, calibrate/flat_disc.hpp); false: the disc crushed under its flats or
  /// cracked off-centre, and its sigma_t is not a tensile strength.
  bool centre_split = true;
  /// Notched Brazilian (specimen.notch_length > 0): the bonds released across the notch, and
  /// the mode-I toughness from the peak load in the small-notch limit [Pa m^0.5].
  int notch_bonds = 0;
  double fracture_toughness = kNaN;

  Container container;
  double mean_radius = 0;
  PackingReport packing;
  std::vector<LabSample> curve;
  std::vector<kernel::BondBreak> breaks;
  kernel::Particles peak_state, final_state;
  std::vector<Vec3> initial_position;
};

}  // namespace rockdem::calibrate
