#include "calibrate/lab_config.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

namespace rockdem::calibrate {
namespace {

using io::ConfigNode;
using io::Range;
namespace dim = io::dim;

}  // namespace

const char* lab_test_name(LabTest test) {
  switch (test) {
    case LabTest::kUcs:
      return "ucs";
    case LabTest::kBrazilian:
      return "brazilian";
    case LabTest::kTriaxial:
      return "triaxial";
  }
  return "?";
}

MaterialConfig read_material(const ConfigNode& m) {
  // Parameter files written by the calibration carry extra keys; they are accepted here.
  m.allow_keys({"k_n", "k_T", "R_n", "R_T", "friction", "density", "rolling_friction",
                "bond_shear_friction", "flat_joint_elements", "flat_joint_radius"});
  MaterialConfig c;
  c.k_n = m.quantity("k_n", dim::kStiffness, Range::positive());
  c.k_T = m.quantity("k_T", dim::kStiffness, Range::positive());
  c.R_n = m.quantity("R_n", dim::kForce, Range::positive());
  c.R_T = m.quantity("R_T", dim::kForce, Range::positive());
  c.friction = m.number("friction", Range::closed(0.0, 10.0), 0.5);
  c.density = m.quantity("density", dim::kDensity, Range::positive());
  c.rolling_friction = m.number("rolling_friction", Range::closed(0.0, 10.0), 0.0);
  c.bond_shear_friction = m.number("bond_shear_friction", Range::closed(0.0, 10.0), 0.0);
  c.flat_joint_elements =
      static_cast<int>(m.integer("flat_joint_elements", 0, kernel::kMaxFlatJointElements, 0));
  if (c.flat_joint_elements == 1 || c.flat_joint_elements == 2)
    m.fail("flat_joint_elements", "must be 0 (point bonds) or in [3, 8]");
  c.flat_joint_radius = m.number("flat_joint_radius", Range{0.0, 1.0, true, false}, 1.0);
  return c;
}

MaterialConfig rescale_material(const MaterialConfig& m, double from_radius, double to_radius) {
  MaterialConfig c = m;
  const double s = to_radius / from_radius;
  c.k_n *= s;
  c.k_T *= s;
  c.R_n *= s * s;
  c.R_T *= s * s;
  return c;
}

double CalibratedRock::strain_rate(double length, double r) const {
  if (dimensionless_rate <= 0.0) return 0.0;
  const double k_n = material.k_n;
  const double scale = length * std::sqrt(material.density * r / k_n) * k_n * r / material.R_n;
  return dimensionless_rate / scale;
}

const char* loading_control_name(LoadingControl control) {
  return control == LoadingControl::kRamp ? "ramp" : "output_samples";
}

LoadingControl read_loading_control(const ConfigNode& loading, LoadingControl fallback) {
  return loading.text("control", {"ramp", "output_samples"}, loading_control_name(fallback)) ==
                 "ramp"
             ? LoadingControl::kRamp
             : LoadingControl::kOutputSamples;
}

kernel::TimeStepEstimate read_time_step_estimate(const ConfigNode& time_step,
                                                 kernel::TimeStepEstimate fallback) {
  return kernel::parse_time_step_estimate(time_step.text(
      "estimate", {"element", "pair", "spectral"}, kernel::time_step_estimate_name(fallback)));
}

CalibratedRock read_calibrated_rock(const std::string& file) {
  const ConfigNode params = ConfigNode::load_file(file);
  CalibratedRock rock;
  if (!params.has("material")) params.fail("material", "is missing: not a rockdem PARAMS.yaml");
  rock.material = read_material(params.section("material"));
  const ConfigNode specimen = params.section("specimen");
  rock.radius = specimen.quantity("radius", dim::kLength, Range::positive());
  rock.radius_ratio = specimen.number("radius_ratio", Range::closed(1.0, 10.0), 1.5);
  rock.bond_gap = specimen.number("bond_gap", Range::closed(0.0, 2.0), 0.1);
  rock.slit_fraction = specimen.number("slit_fraction", slit_fraction_range(), 0.0);
  rock.local_damping = params.section("damping").number("local", Range{0.0, 1.0, false, true}, 0.7);
  const ConfigNode step = params.section("time_step");
  rock.time_step_safety = step.number("safety", Range{0.0, 2.0, true, false}, 0.9);
  rock.time_step_estimate = read_time_step_estimate(step, kernel::TimeStepEstimate::kElement);
  const ConfigNode loading = params.section("loading");
  rock.dimensionless_rate = loading.number("dimensionless_rate", Range::positive(), 0.0);
  rock.approach_factor = loading.number("approach_factor", Range::closed(1.0, 100.0), 1.0);
  rock.control = read_loading_control(loading, LoadingControl::kOutputSamples);
  return rock;
}

namespace {

SpecimenConfig read_specimen(const ConfigNode& s, LabTest test, const CalibratedRock* rock) {
  s.allow_keys({"packing", "file", "shape", "diameter", "height", "width", "thickness", "radius",
                "radius_ratio", "seed", "bond_gap", "slit_fraction", "solid_fraction", "flat_angle",
                "order", "notch_length"});
  SpecimenConfig c;
  const std::string packing = s.text("packing", {"random", "simple_cubic", "file"}, "random");
  c.packing = packing == "random" ? PackingKind::kRandom
              : packing == "file" ? PackingKind::kFile
                                  : PackingKind::kSimpleCubic;
  const std::string shape = s.text("shape", {"cylinder", "disc", "prism", "box"},
                                   test == LabTest::kUcs        ? "cylinder"
                                   : test == LabTest::kTriaxial ? "prism"
                                                                : "disc");
  auto& k = c.container;
  k.shape = shape == "cylinder" ? Shape::kCylinder
            : shape == "disc"   ? Shape::kDisc
            : shape == "prism"  ? Shape::kPrism
                                : Shape::kBox;
  if (test == LabTest::kBrazilian && k.shape != Shape::kDisc)
    s.fail("shape", "the Brazilian test needs shape: disc");
  if (test == LabTest::kTriaxial && k.shape != Shape::kPrism && k.shape != Shape::kBox)
    s.fail("shape",
           "the triaxial test confines the specimen with flat walls: it needs shape: "
           "prism or box");
  if (c.packing == PackingKind::kFile) {
    c.file = s.path_text("file");
    if (!std::filesystem::is_regular_file(c.file))
      s.fail("file", "packing file '" + c.file + "' not found");
  }
  const bool round = k.shape == Shape::kCylinder || k.shape == Shape::kDisc;
  const bool from_file = c.packing == PackingKind::kFile;
  if (round) {
    k.diameter = from_file ? 0.0 : s.quantity("diameter", dim::kLength, Range::positive());
  } else if (!from_file) {
    k.width = s.quantity("width", dim::kLength, Range::positive());
    k.thickness =
        k.shape == Shape::kBox ? s.quantity("thickness", dim::kLength, Range::positive()) : k.width;
  }
  if (!from_file) {
    const double base = round ? k.diameter : k.width;
    const double default_height = k.shape == Shape::kDisc ? 0.5 * base : 2.0 * base;
    k.height = s.quantity("height", dim::kLength, Range::positive(), default_height);
  }
  if (s.has("notch_length")) {
    if (test != LabTest::kBrazilian || from_file)
      s.fail("notch_length", "only the Brazilian test of a generated disc takes a notch");
    c.notch_length = s.quantity("notch_length", dim::kLength, Range::closed(0.0, 0.8 * k.diameter));
  }
  const double flat_deg = s.number("flat_angle", Range::closed(0.0, 60.0), 20.0);
  k.flat_angle = k.shape == Shape::kDisc ? flat_deg * std::numbers::pi / 180.0 : 0.0;
  if (!from_file) {
    c.radius = rock ? s.quantity("radius", dim::kLength, Range::positive(), rock->radius)
                    : s.quantity("radius", dim::kLength, Range::positive());
    const double smallest = std::min(
        {round ? k.diameter : k.width, k.shape == Shape::kBox ? k.thickness : 1e300, k.height});
    if (c.radius * 8.0 > smallest)
      s.fail("radius", "a radius of " + std::to_string(c.radius) +
                           " m leaves fewer than 4 particles across the specimen (smallest "
                           "dimension " +
                           std::to_string(smallest) +
                           " m); allowed: radius <= " + std::to_string(smallest / 8.0) + " m");
  }
  c.radius_ratio =
      s.number("radius_ratio", Range::closed(1.0, 10.0), rock ? rock->radius_ratio : 1.5);
  c.seed = static_cast<std::uint64_t>(s.integer("seed", 0, kMaxPackingSeed, 1));
  c.bond_gap = s.number("bond_gap", Range::closed(0.0, 2.0), rock ? rock->bond_gap : 0.1);
  c.slit_fraction =
      s.number("slit_fraction", slit_fraction_range(), rock ? rock->slit_fraction : 0.0);
  c.solid_fraction = s.number("solid_fraction", Range::closed(0.3, 0.66), 0.61);
  const std::string order = s.text("order", {"spatial", "morton", "shuffled"}, "spatial");
  c.order = order == "morton"     ? ParticleOrder::kMorton
            : order == "shuffled" ? ParticleOrder::kShuffled
                                  : ParticleOrder::kCellSlabs;
  return c;
}

LoadingConfig read_loading(const ConfigNode& l, const MaterialConfig& m, LabTest test,
                           const CalibratedRock* rock, double rock_rate) {
  const bool triaxial = test == LabTest::kTriaxial;
  for (const char* key : {"confining_stress", "servo_gain"})
    if (!triaxial && l.has(key))
      l.fail(key, std::string("only the triaxial test takes it (this is the ") +
                      lab_test_name(test) + " test)");
  l.allow_keys({"strain_rate", "max_strain", "stop_fraction", "approach_factor", "control",
                "platen_friction", "platen_stiffness", "fit_low", "fit_high", "confining_stress",
                "servo_gain"});
  LoadingConfig c;
  c.strain_rate = l.quantity("strain_rate", dim::kRate, Range::open(0.0, 1e4),
                             rock_rate > 0.0 ? rock_rate : 2.5);
  c.max_strain = l.number("max_strain", Range::open(0.0, 0.5), 0.1);
  c.stop_fraction = l.number("stop_fraction", Range::open(0.0, 1.0), 0.7);
  c.approach_factor =
      l.number("approach_factor", Range::closed(1.0, 100.0), rock ? rock->approach_factor : 1.0);
  c.control = read_loading_control(l, rock ? rock->control : LoadingControl::kRamp);
  c.platen_friction = l.number("platen_friction", Range::closed(0.0, 10.0), 0.0);
  c.platen_stiffness = l.quantity("platen_stiffness", dim::kStiffness, Range::positive(), m.k_n);
  c.fit_low = l.number("fit_low", Range::closed(0.0, 0.9), 0.1);
  c.fit_high = l.number("fit_high", Range::closed(0.05, 1.0), 0.5);
  if (c.fit_high <= c.fit_low) l.fail("fit_high", "must exceed loading.fit_low");
  if (triaxial) {
    if (!l.has("confining_stress"))
      l.fail("confining_stress", "is missing: the triaxial test needs sigma_3, e.g. 10 MPa");
    c.confining_stress = l.quantity("confining_stress", dim::kPressure, Range::closed(0.0, 1e10));
    c.servo_gain = l.number("servo_gain", Range::open(0.0, 1.0), 0.5);
  }
  return c;
}

}  // namespace

kernel::SimulationOptions kernel_options(const LabConfig& c) {
  kernel::SimulationOptions o = c.kernel;
  o.bond = {c.material.k_n,
            c.material.k_T,
            c.material.R_n,
            c.material.R_T,
            0.0,
            c.material.bond_shear_friction};
  o.friction = c.material.friction;
  o.rolling_friction = c.material.rolling_friction;
  o.flat_joint.elements = c.material.flat_joint_elements;
  o.flat_joint.radius_factor = c.material.flat_joint_radius;
  return o;
}

LabConfig read_lab_config(const ConfigNode& root, LabTest test) {
  root.allow_keys(
      {"params", "material", "specimen", "loading", "damping", "time_step", "neighbor", "output"});
  LabConfig c;
  c.source = root.file();
  c.test = test;
  if (root.has("params") && root.has("material"))
    root.fail("params", "give either params (a calibrated PARAMS.yaml) or material, not both");
  if (!root.has("params") && !root.has("material"))
    root.fail("material", "is missing (k_n, k_T, R_n, R_T, friction, density), or give params");
  if (!root.has("specimen"))
    root.fail("specimen", "is missing (packing, shape, diameter, radius, ...)");
  std::optional<CalibratedRock> rock;
  if (root.has("params")) {
    c.params_file = root.path_text("params");
    if (!std::filesystem::is_regular_file(c.params_file))
      root.fail("params", "parameter file '" + c.params_file + "' not found");
    rock = read_calibrated_rock(c.params_file);
  }
  const CalibratedRock* calibrated = rock ? &*rock : nullptr;
  c.material = rock ? rock->material : read_material(root.section("material"));
  c.specimen = read_specimen(root.section("specimen"), test, calibrated);
  // Another radius than the file's keeps the calibrated rock (E, nu, sigma_c, sigma_t), as a
  // cut's rock.radius does: the micro-parameters follow by Huang's scaling.
  if (rock && c.specimen.packing != PackingKind::kFile && c.specimen.radius != rock->radius) {
    rock->material = rescale_material(rock->material, rock->radius, c.specimen.radius);
    rock->radius = c.specimen.radius;
    c.material = rock->material;
  }
  // The calibration's dimensionless rate, kept at this specimen's loaded length.
  const auto& k = c.specimen.container;
  const double loaded_length = test == LabTest::kBrazilian ? k.diameter : k.height;
  const double rock_rate =
      rock && loaded_length > 0.0 ? rock->strain_rate(loaded_length, c.specimen.radius) : 0.0;
  c.loading = read_loading(root.section("loading"), c.material, test, calibrated, rock_rate);

  const ConfigNode damping = root.section("damping");
  damping.allow_keys({"local", "viscous"});
  c.kernel.local_damping =
      damping.number("local", Range{0.0, 1.0, false, true}, rock ? rock->local_damping : 0.7);
  c.kernel.viscous_damping = damping.number("viscous", Range::closed(0.0, 1.0), 0.0);

  const ConfigNode step = root.section("time_step");
  step.allow_keys({"safety", "estimate", "fixed"});
  c.kernel.time_step_safety =
      step.number("safety", Range{0.0, 2.0, true, false}, rock ? rock->time_step_safety : 0.9);
  c.kernel.estimate = read_time_step_estimate(
      step, rock ? rock->time_step_estimate : kernel::TimeStepEstimate::kElement);
  c.kernel.fixed_time_step = step.quantity("fixed", io::dim::kTime, Range::non_negative(), 0.0);

  const ConfigNode neighbor = root.section("neighbor");
  neighbor.allow_keys({"skin"});
  // Stored as a length later, once the radius is known; here as a fraction of r_min.
  c.kernel.skin = neighbor.number("skin", Range{0.0, 2.0, true, false}, 0.3);

  const ConfigNode output = root.section("output");
  output.allow_keys({"snapshot", "plot", "samples"});
  c.output.snapshot = output.flag("snapshot", true);
  c.output.plot = output.flag("plot", true);
  c.output.samples = static_cast<int>(output.integer("samples", 10, 1000000, 2000));
  return c;
}

}  // namespace rockdem::calibrate
