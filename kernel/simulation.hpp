#pragma once
// The DEM engine: owns the particle arrays, the bond list, the frictional contact list, the
// walls, and the loops that apply the pure laws to them and integrate in time
// (central difference, seed paper eqs. 3-8).
//
// Forces are computed per interaction into per-interaction arrays and then gathered per
// particle in a fixed order, so results are bit-identical for any thread count.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kernel/bond_lanes_avx.hpp"
#include "kernel/contact_lanes_avx.hpp"
#include "kernel/law_bond_brittle.hpp"
#include "kernel/law_contact_frictional.hpp"
#include "kernel/law_rolling_resistance.hpp"
#include "kernel/law_viscoelastic_boundary.hpp"
#include "kernel/particles.hpp"
#include "kernel/simulation_options.hpp"
#include "kernel/state_visitor.hpp"
#include "kernel/time_step_spectral.hpp"
#include "kernel/tool.hpp"
#include "kernel/wall.hpp"

namespace rockdem::kernel {

/// A broken bond, as recorded when it broke.
struct BondBreak {
  double time;       ///< [s]
  Vec3 position;     ///< contact point [m]
  BondFailure type;  ///< tensile (eq. 14) or shear (eq. 15)
  int i, j;          ///< the two particles
};

/// Thrown when the integration blows up; the message names step, particle and likely cause.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Structure-of-arrays list of pairs with their persistent state.
struct PairArrays {
  std::vector<int> i, j;
  std::vector<Vec3> shear;     ///< tangential displacement u_T [m]
  std::vector<Vec3> force;     ///< force on i this step [N]
  std::vector<Vec3> torque_i;  ///< torque on i this step [N m]
  std::vector<Vec3> torque_j;  ///< torque on j this step [N m]
  std::vector<double> work;    ///< contacts: energy dissipated by sliding this step [J]
  /// Contacts only: the centre distance below which the pair pushes apart [m]. r_i + r_j,
  /// except for a broken bond or a slit pair until it separates: its rest length, so that the
  /// bond's compressive force carries on without a jump when it breaks (no energy injected),
  /// and so that a bond made across a small gap (the cement filling it) still bears
  /// compression once broken. Either way the response does not depend on the absolute size of
  /// the breaking displacement, which keeps Huang's scaling exact (docs/scaling.md). Once the
  /// pair is apart from both its rest length and the touch of its surfaces, it reaches to
  /// r_i + r_j, as any contact that forms on touch.
  std::vector<double> reach;
  std::vector<Vec3> rolling;  ///< contacts only: rolling moment on i [N m]
  std::size_t size() const { return i.size(); }
  void push(int a, int b, const Vec3& s, double contact_reach = 0.0,
            const Vec3& moment = Vec3::Zero());
  void resize_outputs();
};

/// Bumped whenever a kernel change alters simulated results (not just their speed), so that
/// journaled runs of an older kernel are simulated again rather than reused. 2: local damping
/// takes the velocity at t and the critical step includes it. 3: the slit-pair draw mixes the
/// seed first (kernel/pair_draw.hpp), so every slit packing changed; plain-model runs did not.
/// 4: a bond sheared off under compression slides on at the Coulomb limit, a broken or slit
/// pair that separates touches again only at r_i + r_j, the Mohr-Coulomb bond envelope is
/// signed, and the element bound takes the contact lever and the rolling spring.
inline constexpr int kResultsRevision = 4;

/// Wall time spent in each pass of step() since the start [s]; what `rockdem bench` reports.
struct PassSeconds {
  double rebuild = 0, bonds = 0, contacts = 0, gather = 0, walls = 0, tools = 0, integrate = 0;
  double total() const { return rebuild + bonds + contacts + gather + walls + tools + integrate; }
};

/// Where the work done on the spheres has gone [J]. With W the boundary work and E0 the
/// initial kinetic + elastic energy, W + E0 = kinetic + bond + contact + damping + friction +
/// broken + frozen() + boundary_elastic; balance_error() is the relative mismatch. Plastic rolling
/// counts as friction and the rolling springs as contact energy; viscous dissipation is not
/// itemised (off by default): with it on, it shows as error.
struct EnergyBudget {
  double boundary_work = 0;     ///< work of the moving walls and tools on the spheres
  double initial = 0;           ///< kinetic + elastic energy at the first step
  double kinetic = 0;           ///< translational + rotational, half-step velocities
  double bond_elastic = 0;      ///< stored in intact bonds
  double contact_elastic = 0;   ///< stored in touching sphere-sphere and sphere-wall contacts
  double damping = 0;           ///< dissipated by local (Cundall) damping and anchor dashpots
  double friction = 0;          ///< dissipated by Coulomb sliding and plastic rolling
  double broken = 0;            ///< released by breaking bonds (less what their contacts keep)
  double boundary_elastic = 0;  ///< stored in the springs of anchored spheres (add_anchor)
  /// Kinetic energy of spheres as they were put to sleep (set_awake).
  double asleep = 0;
  /// Kinetic energy of spheres frozen on leaving the domain (options.freeze_escaped).
  double escaped = 0;
  /// Kinetic energy of spheres taken out of play (remove_from_play) and the elastic energy of
  /// the contacts they left: debris swept away between cutting passes.
  double swept = 0;
  /// Energy taken out of the scene with spheres that stop for good or for a while.
  double frozen() const { return asleep + escaped + swept; }
  double balance_error() const;
};

class Simulation {
 public:
  /// Throws std::invalid_argument naming the bad option.
  Simulation(Particles particles, const SimulationOptions& options);

  /// Bonds every pair whose surface gap is at most gap_ratio x the pair's mean radius.
  /// Returns the number of bonds created.
  int bond_neighbours(double gap_ratio);
  /// Bonds i and j at their current distance (the bond is stress-free as created).
  void add_bond(int i, int j);
  /// Leaves a seeded random `fraction` of the intact bonds unbonded, as slit interfaces
  /// (Potyondy 2012's slit flat joints): a slit pair bears compression from its installed
  /// length (the bond's rest length, even across a gap), slides with Coulomb friction and
  /// carries rolling resistance, but takes no tension and has no cohesion, as a bond broken
  /// at rest would. No break is recorded. Whether a pair is slit depends only on the seed and
  /// the pair, so the same packing and seed give the same slits. Call before the first step;
  /// returns the number of bonds slit.
  int slit_bonds(double fraction, std::uint64_t seed);
  /// Releases the intact bonds i-j for which `selected(i, j)` is true, as slit_bonds does (a
  /// pre-cut notch: compression and friction across it, no tension, no break recorded). Call
  /// before the first step; returns the number released.
  int release_bonds(const std::function<bool(int, int)>& selected);
  /// Ties sphere a to where it is now by the springs and dashpots of `p` (a viscoelastic
  /// boundary, kernel/law_viscoelastic_boundary.hpp); the sphere stays free to move. Their
  /// stiffness enters the critical time step, their damping its viscous limit; the springs'
  /// energy is booked as `boundary_elastic`, the dashpots' work as `damping`. Call before the
  /// first step; throws std::invalid_argument for a sphere that does not exist or a negative
  /// coefficient.
  void add_anchor(int a, const AnchorParams& p);
  int anchor_count() const { return static_cast<int>(anchors_.sphere.size()); }
  /// Anchor k: its sphere and its springs and dashpots.
  std::pair<int, const AnchorParams&> anchor(int k) const {
    return {anchors_.sphere[k], anchors_.params[k]};
  }
  /// Adds a wall and returns its index. Walls never bond.
  int add_wall(const Wall& wall);
  /// Adds a rigid tool and returns its index; its contact stiffness enters the critical time
  /// step. Throws std::invalid_argument if its mesh is not closed or a stiffness is not > 0.
  int add_tool(const Tool& tool);
  /// Moves tool k to a new start (a new cutting pass): takes its surface (world frame), the
  /// pivot it is given about, and its motion (axis, velocity, angular speed, free rolling with
  /// inertia and bearing moment) from `start`; its rotation angle and contact history restart
  /// from zero and the lists are rebuilt at the next step. Its stiffness, friction, work and
  /// last reaction carry on. Throws std::invalid_argument as add_tool does.
  void place_tool(int k, const Tool& start);
  Tool& tool(int k) { return tools_[k]; }
  const Tool& tool(int k) const { return tools_[k]; }
  int tool_count() const { return static_cast<int>(tools_.size()); }
  /// Puts to sleep every sphere whose flag is 0 and wakes those whose flag is 1. A sleeping
  /// sphere is held where it is at zero velocity, skips integration, and the bonds and contacts
  /// between two sleeping spheres keep their last force instead of being recomputed: exact,
  /// since neither end moves. Its kinetic energy is booked as `asleep`. A sphere a tool may
  /// touch before the next neighbour build (on its candidate list) is never put to sleep, and
  /// is woken at the build that finds it, whatever the flags say. For far-field rock
  /// that a tool has not reached (or has left behind): the cost follows the active region.
  void set_awake(const std::vector<unsigned char>& awake);
  /// Spheres currently asleep.
  int asleep_count() const;
  /// Takes spheres out of play for good, where they are: they stop, are held, and touch
  /// nothing any more (no sphere, wall or tool contacts); bonds among them stay, unstressed
  /// from then on. For debris swept away between the passes of a cutting test. Their kinetic
  /// energy and that of the contacts they leave are booked as `swept`. Remove whole detached
  /// clusters: an intact bond to a sphere still in play would hold that sphere in place.
  void remove_from_play(const std::vector<int>& spheres);
  /// Spheres taken out of play (remove_from_play).
  int removed_count() const;

  void step();
  void run(long steps);

  const Particles& particles() const { return particles_; }
  /// Mutable access for boundary conditions; call invalidate() after moving particles.
  Particles& particles() { return particles_; }
  void invalidate() { needs_rebuild_ = true; }
  /// Saves or restores everything that evolves (kernel/simulation_state.cpp). Loading needs a
  /// simulation built the same way (same spheres, bonds, walls and tools); it throws
  /// StateMismatch naming what differs. A restored run continues bit for bit.
  void visit_state(StateVisitor& v);
  Wall& wall(int k) { return walls_[k]; }
  const Wall& wall(int k) const { return walls_[k]; }
  int wall_count() const { return static_cast<int>(walls_.size()); }
  const SimulationOptions& options() const { return options_; }

  double time() const { return time_; }  ///< [s]
  long steps() const { return steps_; }
  double time_step() const;                                   ///< dt in use [s]
  double critical_time_step() const { return dt_critical_; }  ///< latest dt_cr estimate [s]
  /// The latest Lanczos estimate, when options.estimate is kSpectral (zeros otherwise).
  const SpectralEstimate& spectral_estimate() const { return last_spectral_; }
  /// The Lanczos estimates this object made (a restored run counts from the restore), and the
  /// range of their ratios to the element bound (the factor applied to it) [-].
  struct SpectralRecord {
    long estimates = 0;
    double ratio_min = 0.0, ratio_max = 0.0;
    int last_build = 0;  ///< rebuilds() at the latest estimate; the interval counts from it
  };
  const SpectralRecord& spectral_record() const { return spectral_record_; }
  /// The assembled linear system of the current lists (kernel/time_step_spectral.hpp),
  /// without the pairs whose two ends are held and the boundaries' springs on held spheres.
  std::vector<LinearInteraction> linear_interactions() const;
  int rebuilds() const { return rebuilds_; }
  int bond_count() const { return static_cast<int>(bonds_.size()); }
  int intact_bond_count() const { return intact_bonds_; }
  const std::vector<BondBreak>& breaks() const { return breaks_; }
  /// Mean number of intact bonds per particle [-].
  double coordination_number() const;
  const PairArrays& bonds() const { return bonds_; }
  const std::vector<unsigned char>& bond_intact() const { return bond_intact_; }
  const std::vector<double>& bond_rest_length() const { return bond_rest_; }
  /// Elastic energy in intact bonds [J].
  double bond_energy() const;
  /// Frictional contacts currently touching.
  int touching_contacts() const;
  /// Work done on the spheres by the moving walls and tools since the start [J].
  double boundary_work() const;
  /// Throws InstabilityError if the kinetic energy exceeds the initial kinetic energy plus the
  /// boundary work: without a source of energy, that only happens when the integration is
  /// unstable. Costs O(N); call it every few hundred steps.
  void check_energy_balance();
  /// Spheres frozen after leaving the domain (options.freeze_escaped).
  int escaped_count() const { return escaped_; }
  const PassSeconds& pass_seconds() const { return pass_seconds_; }
  /// The energy budget now; O(N + bonds + contacts).
  EnergyBudget energy() const;
  /// Elastic energy in touching sphere-sphere and sphere-wall contacts [J].
  double contact_energy() const;
  /// Bytes held by the particle, bond, contact and wall arrays (capacities) [B].
  std::size_t memory_bytes() const;

 private:
  void rebuild();
  /// Pairs that may touch before the next build, sorted: those within a skin of their radius
  /// sum, and broken bonds within a skin of their rest length.
  std::vector<std::pair<int, int>> contact_candidates() const;
  void update_time_step();
  void estimate_spectral_ratio(double element_omega);  // Lanczos; sets spectral_ratio_
  /// omega_max by the element (or pair) estimate over the current lists [rad/s].
  double element_max_frequency() const;
  /// Each sphere's entries in `pairs` (pair index x 2 + side); with `keep`, only the pairs
  /// whose flag is set.
  void build_gather(const PairArrays& pairs, std::vector<int>& start, std::vector<int>& entries,
                    const std::vector<unsigned char>* keep = nullptr);
  void compute_bond_forces();
  PairKinematics pair_kinematics(int i, int j) const;  // of spheres i and j now
  void compute_bond(long b, double dt);
  void compute_flat_joint(long b, double dt);
  /// The flat-joint pass's serial part: sums the step's slip work and released energy in bond
  /// order, records each element break, and turns an interface whose last element broke into
  /// a frictional contact.
  void break_flat_joints();
  bool flat_joints() const { return options_.flat_joint.elements > 0; }
  void visit_flat_joints(StateVisitor& v);  // checkpoint part of visit_state
  template <class D>
  void compute_bond_lanes(const long* b, double dt);
  BondArraysView bond_arrays_view();
  void break_bonds();
  /// Turns intact bond b into a frictional contact reaching to its rest length (a break or a
  /// slit) with the given shear history [m]; the caller resizes the contact outputs.
  void release_bond(std::size_t b, const Vec3& shear = Vec3::Zero());
  /// A broken bond's shear displacement [m] scaled down to the Coulomb limit of its contact at
  /// this overlap [m] (mu k_n overlap / k_T), or unchanged below it.
  Vec3 coulomb_capped_shear(const Vec3& shear, double overlap) const;
  /// Flags the broken bonds whose contact has separated (its reach back at the radius sum,
  /// compute_contact_forces): they reach to their rest length no more.
  void mark_separated_bonds();
  void compute_contact_forces();
  void compute_contact(long c, double dt);
  template <class D>
  void compute_contact_lanes(const long* c, double dt);
  ContactArraysView contact_arrays_view();
  void gather_forces();
  void compute_wall_forces();
  void compute_tool_forces();
  void find_tool_candidates(Tool& tool);
  void move_tools();
  double tool_travel_excess() const;
  void apply_anchors();
  double anchor_spring_energy() const;
  void integrate();
  void integrate_sphere(long a, double dt, double alpha, bool orient);
  [[noreturn]] void report_instability(int particle, const char* what) const;
  [[noreturn]] void report_fast_wall(const Wall& w) const;
  [[noreturn]] void report_fast_tool(const Tool& t, double travel) const;
  void freeze_escaped();

  Particles particles_;
  SimulationOptions options_;
  FrictionalParams contact_{};
  RollingParams rolling_{};
  std::vector<Wall> walls_;
  std::vector<Tool> tools_;
  std::vector<unsigned char> asleep_;   // empty: everything awake
  std::vector<unsigned char> removed_;  // empty: everything in play
  // With sleepers, the items the per-step loops visit, in ascending order: awake spheres, and
  // bonds and contacts with an awake end. The loops' cost and their parallel threshold then
  // follow the active region, not the block. Rebuilt at the first step after the sleepers or
  // the contact list change; a broken bond's new contact is appended at once.
  struct ActiveItems {
    std::vector<int> particles, bonds, contacts;
    bool stale = true;
  };
  ActiveItems active_;
  void refresh_active();

  PairArrays bonds_;
  std::vector<double> bond_rest_;
  std::vector<double> bond_reduced_mass_;
  std::vector<unsigned char> bond_intact_;
  // Per bond: broken, and its contact has since separated; it then touches at the radius sum.
  std::vector<unsigned char> bond_separated_;
  std::vector<unsigned char> bond_failure_;  // per step: BondFailure of each bond
  // Flat joints only (empty otherwise), per bond: the interface, its element centroid
  // distance [m], and this step's element breaks and released energy [J].
  std::vector<FlatJointState> flat_joint_;
  std::vector<double> flat_joint_rho_;
  std::vector<unsigned char> flat_joint_broken_now_;
  std::vector<double> flat_joint_released_;
  std::vector<int> bond_gather_start_, bond_gather_;
  std::vector<std::vector<int>> bonded_to_;  // per particle: bond indices (for exclusion)
  int intact_bonds_ = 0;
  bool bond_gather_dirty_ = true;
  bool use_avx_ = false;           // options_.avx_bonds and the CPU has AVX
  bool use_avx_contacts_ = false;  // the CPU has AVX

  // Per-candidate results of the wall and tool passes, kept between steps so that these
  // passes allocate nothing once their candidate lists have reached full size.
  struct BoundaryScratch {
    std::vector<Vec3> on_sphere, at;
    std::vector<double> slip, overlap;
    std::vector<unsigned char> touching;
  };
  BoundaryScratch boundary_scratch_;
  void report_tool_penetration(const Tool& t, int sphere, double overlap) const;

  struct Anchors {
    std::vector<int> sphere;
    std::vector<Vec3> rest;
    std::vector<AnchorParams> params;
  };
  Anchors anchors_;

  PairArrays contacts_;
  std::vector<int> contact_gather_start_, contact_gather_;
  bool contact_gather_dirty_ = true;

  std::vector<Vec3> position_at_rebuild_;
  std::vector<BondBreak> breaks_;
  bool needs_rebuild_ = true;
  double max_displacement_ = 0.0;
  double dt_ = 0.0;
  double dt_critical_ = 0.0;
  SpectralEstimate last_spectral_;
  double spectral_ratio_ = 0.0;    // applied to the element bound; 0 before the first estimate
  int builds_since_spectral_ = 0;  // neighbour builds that reused spectral_ratio_
  SpectralRecord spectral_record_;
  double time_ = 0.0;
  long steps_ = 0;
  int rebuilds_ = 0;
  int escaped_ = 0;
  double boundary_work_ = 0.0;
  PassSeconds pass_seconds_;
  // Energy accounting (energy()): damping work is kept per particle so that its sum does not
  // depend on the thread count; friction and broken-bond energy are summed in fixed order.
  std::vector<double> damping_work_;
  double friction_work_ = 0.0;
  double broken_energy_ = 0.0;
  double asleep_energy_ = 0.0;   // EnergyBudget::asleep
  double escaped_energy_ = 0.0;  // EnergyBudget::escaped
  double swept_energy_ = 0.0;    // EnergyBudget::swept
  double initial_energy_ = -1.0;
};

}  // namespace rockdem::kernel
