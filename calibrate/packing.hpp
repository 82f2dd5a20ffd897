#pragma once
// Sphere packings for specimens. Random packings are generated in dimensionless form (mean
// radius 1) and scaled to the requested radius, so one cached packing serves every study.
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/vec.hpp"

namespace rockdem::calibrate {

using kernel::Vec3;

enum class Shape { kCylinder, kDisc, kPrism, kBox };
const char* shape_name(Shape s);

/// Container of a specimen. Axis z; the section is centred on x = y = 0 and z runs from 0 to
/// height. A disc's thickness is its height; its diameter lies in the x-y plane and it is
/// loaded along y, with loading flats at |y| = R cos(flat_angle/2).
struct Container {
  Shape shape = Shape::kCylinder;
  double diameter = 0.0;    ///< cylinder, disc [m or mean radii]
  double width = 0.0;       ///< prism (square section), box (x extent) [m or mean radii]
  double thickness = 0.0;   ///< box (y extent) [m or mean radii]
  double height = 0.0;      ///< z extent (a disc's thickness) [m or mean radii]
  double flat_angle = 0.0;  ///< disc: angle subtended by each loading flat [rad]; 0: none

  double volume() const;
  /// Half-height of the disc flats, R cos(flat_angle/2) (R without flats).
  double flat_half_height() const;
  /// Moves a sphere of radius r so that it lies inside.
  void confine(Vec3& x, double r) const;
  /// Uniform point inside, keeping a margin r from the boundary; u in [0,1)^3.
  Vec3 point_inside(const Vec3& u, double r) const;
  /// Distance from a point inside to the nearest wall (flats included); negative outside.
  double wall_distance(const Vec3& x) const;
  Container scaled(double factor) const;
};

struct Packing {
  std::vector<Vec3> position;  ///< [m] (or mean radii in dimensionless form)
  std::vector<double> radius;
  std::size_t size() const { return radius.size(); }
};

struct PackingReport {
  double porosity = 0.0;      ///< 1 - sphere volume / container volume [-]
  double mean_overlap = 0.0;  ///< mean overlap of touching pairs / mean radius [-]
  double max_overlap = 0.0;   ///< largest overlap / mean radius [-]
  /// Neighbours per sphere within kCoordinationGap x their mean radius of touching [-].
  double coordination = 0.0;
  /// The same over the bulk: spheres at least kBulkSkin mean radii from every wall [-]. The
  /// walls loosen the layers next to them, and a packing's sphere count is set by its solid
  /// fraction walls included, so a small container's bulk is denser (docs/laboratory.md,
  /// "The bulk of a packing").
  double bulk_coordination = 0.0;
  int bulk_spheres = 0;             ///< spheres in that bulk
  double generation_seconds = 0.0;  ///< wall time to generate (0 if read from cache) [s]
  int relaxation_sweeps = 0;
  bool from_cache = false;
  std::string cache_file;
};

struct RandomPackingOptions {
  double radius_ratio = 1.5;     ///< r_max / r_min of the uniform radius distribution [-]
  double solid_fraction = 0.61;  ///< target 1 - porosity, walls included [-]
  std::uint64_t seed = 1;
  double overlap_tolerance = 2e-3;  ///< stop relaxing when max overlap / mean radius is below
  int max_sweeps = 8000;            ///< FIRE steps at most
};

/// Radius expansion with frictionless geometric relaxation inside the container. Container
/// dimensions are in mean radii. Deterministic for a seed.
Packing generate_random_packing(const Container& container, const RandomPackingOptions& options,
                                PackingReport* report);

/// Simple-cubic lattice of equal spheres of radius r filling the container; returns the
/// container shrunk to the lattice's extent through *fitted.
Packing generate_simple_cubic(const Container& container, double r, Container* fitted);

/// Reads "x y z r" rows in metres (Yade's ymport.textExt format; more columns ignored, '#'
/// comments); throws io::InputError naming the file and line.
Packing read_packing_text(const std::string& path);
/// The same rows from memory; `path` only names the source in messages.
Packing parse_packing_text(const std::string& text, const std::string& path);

/// Gap that counts a pair as neighbours in PackingReport::coordination, as a fraction of the
/// pair's mean radius: the default bond gap [-].
inline constexpr double kCoordinationGap = 0.1;
/// Distance from the walls beyond which a sphere's centre is in the bulk [mean radii].
inline constexpr double kBulkSkin = 5.0;

/// Overlap statistics, porosity and coordination of a packing in its container.
void measure_packing(const Packing& p, const Container& c, double mean_radius,
                     PackingReport* report);
/// Only the coordination fields of the report (a cached packing keeps the rest).
void measure_coordination(const Packing& p, const Container& c, double mean_radius,
                          PackingReport* report);

/// Dimensionless random packing from the on-disk cache (HDF5), generating and storing it on a
/// miss. The key covers everything that defines the packing.
Packing cached_random_packing(const Container& dimensionless, const RandomPackingOptions& options,
                              PackingReport* report);

/// Folder of the packing cache: $ROCKDEM_CACHE, else $HOME/.cache/rockdem.
std::string packing_cache_folder();

}  // namespace rockdem::calibrate
