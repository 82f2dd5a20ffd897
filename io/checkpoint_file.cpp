#include "io/checkpoint_file.hpp"

#include <H5Cpp.h>

#include <filesystem>
#include <memory>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace rockdem::io {
namespace {

using kernel::Vec3;
constexpr const char* kFormat = "rockdem-checkpoint-4";

// Shared by both directions: where in the group tree the visitor is.
class Hdf5Visitor : public kernel::StateVisitor {
 public:
  explicit Hdf5Visitor(H5::H5File& file) : file_(file) {}
  void group(const std::string& name, const std::function<void()>& body) override {
    const std::string outer = path_;
    path_ += "/" + name;
    enter_group();
    body();
    path_ = outer;
  }

 protected:
  virtual void enter_group() {}
  std::string at(const char* name) const { return path_ + "/" + name; }
  H5::H5File& file_;
  std::string path_;
};

class Writer final : public Hdf5Visitor {
 public:
  using Hdf5Visitor::Hdf5Visitor;
  bool loading() const override { return false; }
  void value(const char* name, double& v) override {
    put(name, &v, 1, 1, H5::PredType::NATIVE_DOUBLE);
  }
  void value(const char* name, long& v) override { put(name, &v, 1, 1, H5::PredType::NATIVE_LONG); }
  void value(const char* name, Vec3& v) override {
    put(name, v.data(), 1, 3, H5::PredType::NATIVE_DOUBLE);
  }
  void array(const char* name, std::vector<double>& v) override {
    put(name, v.data(), v.size(), 1, H5::PredType::NATIVE_DOUBLE);
  }
  void array(const char* name, std::vector<long>& v) override {
    put(name, v.data(), v.size(), 1, H5::PredType::NATIVE_LONG);
  }
  void array(const char* name, std::vector<int>& v) override {
    put(name, v.data(), v.size(), 1, H5::PredType::NATIVE_INT);
  }
  void array(const char* name, std::vector<unsigned char>& v) override {
    put(name, v.data(), v.size(), 1, H5::PredType::NATIVE_UCHAR);
  }
  void array(const char* name, std::vector<Vec3>& v) override {
    put(name, v.empty() ? nullptr : v[0].data(), v.size(), 3, H5::PredType::NATIVE_DOUBLE);
  }
  void array(const char* name, std::vector<Eigen::Quaterniond>& v) override {
    put(name, v.empty() ? nullptr : v[0].coeffs().data(), v.size(), 4, H5::PredType::NATIVE_DOUBLE);
  }
  void text(const char* name, std::string& v) override {
    put(name, v.data(), v.size(), 1, H5::PredType::NATIVE_CHAR);
  }

 private:
  void enter_group() override { file_.createGroup(path_); }
  void put(const char* name, const void* data, std::size_t rows, std::size_t columns,
           const H5::PredType& type) {
    const hsize_t dims[2] = {rows, columns};
    H5::DataSet set = file_.createDataSet(at(name), type, H5::DataSpace(columns > 1 ? 2 : 1, dims));
    if (rows > 0) set.write(data, type);
  }
};

class Reader final : public Hdf5Visitor {
 public:
  Reader(H5::H5File& file, std::uintmax_t file_bytes) : Hdf5Visitor(file), bytes_(file_bytes) {}
  bool loading() const override { return true; }
  void value(const char* name, double& v) override { get_one(name, &v, 1, H5T_FLOAT); }
  void value(const char* name, long& v) override { get_one(name, &v, 1, H5T_INTEGER); }
  void value(const char* name, Vec3& v) override { get_one(name, v.data(), 3, H5T_FLOAT); }
  void array(const char* name, std::vector<double>& v) override { get(name, v, 1, H5T_FLOAT); }
  void array(const char* name, std::vector<long>& v) override { get(name, v, 1, H5T_INTEGER); }
  void array(const char* name, std::vector<int>& v) override { get(name, v, 1, H5T_INTEGER); }
  void array(const char* name, std::vector<unsigned char>& v) override {
    get(name, v, 1, H5T_INTEGER);
  }
  void array(const char* name, std::vector<Vec3>& v) override { get(name, v, 3, H5T_FLOAT); }
  void array(const char* name, std::vector<Eigen::Quaterniond>& v) override {
    get(name, v, 4, H5T_FLOAT);
  }
  void text(const char* name, std::string& v) override {
    std::vector<char> chars;
    get(name, chars, 1, H5T_INTEGER);
    v.assign(chars.begin(), chars.end());
  }

 private:
  // Opens a dataset and checks its type class and shape; returns its number of rows.
  H5::DataSet open(const char* name, std::size_t columns, H5T_class_t type_class, hsize_t* rows) {
    if (!file_.nameExists(at(name))) throw kernel::StateMismatch("'" + at(name) + "' is missing");
    H5::DataSet set = file_.openDataSet(at(name));
    if (set.getTypeClass() != type_class)
      throw kernel::StateMismatch("'" + at(name) + "' has the wrong number type");
    const H5::DataSpace space = set.getSpace();
    const int rank = space.getSimpleExtentNdims();
    hsize_t dims[2] = {0, 1};
    if (rank != (columns > 1 ? 2 : 1))
      throw kernel::StateMismatch("'" + at(name) + "' has the wrong shape");
    space.getSimpleExtentDims(dims);
    if (dims[1] != columns) throw kernel::StateMismatch("'" + at(name) + "' has the wrong shape");
    if (dims[0] * columns > bytes_)  // a corrupt size would otherwise allocate without bound
      throw kernel::StateMismatch("'" + at(name) + "' claims more values than the file holds");
    *rows = dims[0];
    return set;
  }
  template <class T>
  void get(const char* name, std::vector<T>& v, std::size_t columns, H5T_class_t type_class) {
    hsize_t rows = 0;
    H5::DataSet set = open(name, columns, type_class, &rows);
    v.resize(rows);
    if (rows > 0) set.read(static_cast<void*>(v.data()), native<T>());
  }
  template <class T>
  void get_one(const char* name, T* data, std::size_t columns, H5T_class_t type_class) {
    hsize_t rows = 0;
    H5::DataSet set = open(name, columns, type_class, &rows);
    if (rows != 1) throw kernel::StateMismatch("'" + at(name) + "' is not a single value");
    set.read(data, native<T>());
  }
  template <class T>
  static const H5::PredType& native() {
    if constexpr (std::is_same_v<T, long>)
      return H5::PredType::NATIVE_LONG;
    else if constexpr (std::is_same_v<T, int>)
      return H5::PredType::NATIVE_INT;
    else if constexpr (std::is_same_v<T, unsigned char>)
      return H5::PredType::NATIVE_UCHAR;
    else if constexpr (std::is_same_v<T, char>)
      return H5::PredType::NATIVE_CHAR;
    else
      return H5::PredType::NATIVE_DOUBLE;  // double, Vec3, quaternion coefficients
  }
  std::uintmax_t bytes_;
};

}  // namespace

void write_checkpoint(const std::string& path, const StateFunction& visit) {
  const std::string tmp = temporary_path_for(path);
  {
    H5::Exception::dontPrint();
    H5::H5File file(tmp, H5F_ACC_TRUNC);
    Writer w(file);
    std::string format = kFormat;
    w.text("format", format);
    visit(w);
  }
  commit_temporary(tmp, path);
}

void read_checkpoint(const std::string& path, const StateFunction& visit) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such checkpoint file");
  const auto bytes = std::filesystem::file_size(path);
  try {
    H5::Exception::dontPrint();
    if (!H5::H5File::isHdf5(path))
      throw InputError(path + ": not an HDF5 file (a rockdem checkpoint is one)");
    H5::H5File file(path, H5F_ACC_RDONLY);
    Reader r(file, bytes);
    std::string format;
    r.text("format", format);
    if (format != kFormat)
      throw InputError(path + ": checkpoint format '" + format + "', this rockdem reads '" +
                       kFormat + "'");
    visit(r);
  } catch (const kernel::StateMismatch& e) {
    throw InputError(path + ": checkpoint does not fit this case: " + e.what());
  } catch (const H5::Exception& e) {
    throw InputError(path + ": unreadable checkpoint (" + e.getDetailMsg() + ")");
  }
}

}  // namespace rockdem::io
