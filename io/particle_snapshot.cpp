#include "io/particle_snapshot.hpp"

#include <H5Cpp.h>

#include <filesystem>
#include <sstream>

#include "io/atomic_file.hpp"

namespace rockdem::io {
namespace {

void write_vectors(H5::H5File& file, const std::string& name, const std::vector<kernel::Vec3>& v) {
  std::vector<double> flat;
  flat.reserve(3 * v.size());
  for (const auto& x : v) flat.insert(flat.end(), {x[0], x[1], x[2]});
  const hsize_t dims[2] = {v.size(), 3};
  H5::DataSpace space(2, dims);
  file.createDataSet(name, H5::PredType::NATIVE_DOUBLE, space)
      .write(flat.data(), H5::PredType::NATIVE_DOUBLE);
}

template <class T>
void write_scalars(H5::H5File& file, const std::string& name, const std::vector<T>& v,
                   const H5::PredType& type) {
  const hsize_t dims[1] = {v.size()};
  H5::DataSpace space(1, dims);
  file.createDataSet(name, type, space).write(v.data(), type);
}

std::string attribute(const std::string& name, const std::string& type, const std::string& h5,
                      std::size_t n, int components, const std::string& number_type) {
  std::ostringstream s;
  s << "   <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
    << "    <DataItem Dimensions=\"" << n << (components > 1 ? " 3" : "") << "\" NumberType=\""
    << number_type << "\" Precision=\"" << (number_type == "Float" ? 8 : 4) << "\" Format=\"HDF\">"
    << h5 << ":/" << name << "</DataItem>\n   </Attribute>\n";
  return s.str();
}

}  // namespace

void write_particle_snapshot(const std::string& base_path, const kernel::Particles& p,
                             const SnapshotFields& fields, double time) {
  const std::string h5_path = base_path + ".h5";
  const std::string tmp = temporary_path_for(h5_path);
  {
    H5::H5File file(tmp, H5F_ACC_TRUNC);
    write_vectors(file, "position", p.position);
    write_vectors(file, "velocity", p.velocity);
    write_scalars(file, "radius", p.radius, H5::PredType::NATIVE_DOUBLE);
    std::vector<int> broken = fields.broken_bonds;
    broken.resize(p.size(), 0);
    write_scalars(file, "broken_bonds", broken, H5::PredType::NATIVE_INT);
    std::vector<kernel::Vec3> disp = fields.displacement;
    disp.resize(p.size(), kernel::Vec3::Zero());
    write_vectors(file, "displacement", disp);
  }
  commit_temporary(tmp, h5_path);

  const std::string h5 = std::filesystem::path(h5_path).filename().string();
  const std::size_t n = p.size();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Uniform\">\n"
    << "   <Time Value=\"" << time << "\"/>\n"
    << "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
    << "   <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" << n
    << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
    << ":/position</DataItem>\n   </Geometry>\n"
    << attribute("radius", "Scalar", h5, n, 1, "Float")
    << attribute("velocity", "Vector", h5, n, 3, "Float")
    << attribute("displacement", "Vector", h5, n, 3, "Float")
    << attribute("broken_bonds", "Scalar", h5, n, 1, "Int") << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_file_atomically(base_path + ".xdmf", x.str());
}

}  // namespace rockdem::io
