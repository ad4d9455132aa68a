// SaveHDF5: one HDF5 file per run, OutDir/<File>, with a time series of the element and bond
// state (docs/output-formats.md lists every dataset). Each run of the plugin appends a frame to
// chunked, deflate-compressed datasets extendible along their first (frame) axis:
//   /time (T) s, /iteration (T)
//   /elements/position, velocity, angular_velocity (T x N x 3), orientation (T x N x 4: w x y z)
//   /bonds/broken (T x M, 0/1), /bonds/axial_force (T x M) N
// plus the static /elements/radius (N), /bonds/first and /bonds/second (M). Every dataset has
// the attributes "units" and "description".
// While the run goes the file is OutDir/<File>.part and is flushed after each frame, so a crash
// leaves a readable file holding the frames written so far (the datasets are created, at the
// size of the domain then, by the first frame); when the plugin is destroyed at the
// end of the run, the file is closed and renamed to OutDir/<File> (atomic). A run restarted from
// a checkpoint reopens the .part file and cuts its series back to the checkpoint's frames. Then, when a
// WriteSensors plugin of this run wrote OutDir/<Sensors> (default Sensors.txt), its columns are
// added as /sensors/<column> (one value per sensor row) with the column's unit.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <hdf5.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"File", "string", "Results.h5", "", "output file name, in OutDir"},
    {"Sensors", "string", "Sensors.txt", "",
     "the WriteSensors file of the run (in OutDir) whose columns are copied to /sensors"},
    {"Compression", "int", "1", "0..9",
     "deflate level of the frame datasets (0: none, much faster on large samples)"},
};

// ": <the system's reason>" after a failed HDF5 call that set errno (a full disk), else "".
std::string Cause() { return errno != 0 ? std::string(": ") + std::strerror(errno) : ""; }

// Throws when an HDF5 call failed (negative id or status).
hid_t Check(hid_t result, const std::string& what) {
  if (result < 0)
    throw Util::Error("HDF5: cannot " + what + Cause(), {},
                      "check OutDir, its permissions and free space");
  return result;
}

void StringAttribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = Check(H5Tcopy(H5T_C_S1), "create a string type");
  H5Tset_size(type, value.size() + 1);
  const hid_t space = Check(H5Screate(H5S_SCALAR), "create a scalar space");
  const hid_t attribute =
      Check(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), "add an attribute");
  Check(H5Awrite(attribute, type, value.c_str()), "write an attribute");
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

void Describe(hid_t object, const std::string& units, const std::string& description) {
  StringAttribute(object, "units", units);
  StringAttribute(object, "description", description);
}

// A dataset of shape (frames, frameShape...) growing by one frame per Append: frameShape {} for
// one value per frame, {n} or {n, components} for arrays.
class Series {
public:
  Series(hid_t parent, const char* name, hid_t type, std::vector<hsize_t> frameShape, int level,
         const std::string& units, const std::string& description)
      : type_(type), dims_(std::move(frameShape)) {
    std::vector<hsize_t> initial{0}, maximum{H5S_UNLIMITED}, chunk{1};
    for (hsize_t d : dims_) {
      initial.push_back(d);
      maximum.push_back(d);
      chunk.push_back(std::max<hsize_t>(d, 1));
      empty_ = empty_ || d == 0;
    }
    if (dims_.empty()) chunk[0] = 1024; // one value per frame: chunks of many frames
    const hid_t space = Check(H5Screate_simple(static_cast<int>(initial.size()), initial.data(),
                                               maximum.data()),
                              "create a data space");
    const hid_t properties = Check(H5Pcreate(H5P_DATASET_CREATE), "create properties");
    Check(H5Pset_chunk(properties, static_cast<int>(chunk.size()), chunk.data()), "chunk");
    if (level > 0 && !dims_.empty()) {
      H5Pset_shuffle(properties);
      Check(H5Pset_deflate(properties, static_cast<unsigned>(level)), "set deflate");
    }
    id_ = Check(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, properties, H5P_DEFAULT),
                std::string("create the dataset ") + name);
    H5Pclose(properties);
    H5Sclose(space);
    Describe(id_, units, description);
  }
  // The dataset `name` of a file being continued after a restart, cut back to its first
  // `frames` frames (those of the checkpoint).
  Series(hid_t parent, const char* name, hid_t type, hsize_t frames) : type_(type) {
    id_ = Check(H5Dopen2(parent, name, H5P_DEFAULT), std::string("open the dataset ") + name);
    const hid_t space = Check(H5Dget_space(id_), "get a data space");
    std::vector<hsize_t> size(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, size.data(), nullptr);
    H5Sclose(space);
    if (size.empty() || size[0] < frames)
      throw Util::Error(std::string("the HDF5 dataset ") + name + " holds fewer frames than at "
                        "the checkpoint", {}, "keep OutDir as the run left it, or start again");
    dims_.assign(size.begin() + 1, size.end());
    for (hsize_t d : dims_) empty_ = empty_ || d == 0;
    frames_ = size[0] = frames;
    Check(H5Dset_extent(id_, size.data()), std::string("cut back the dataset ") + name);
  }
  ~Series() { H5Dclose(id_); }
  hsize_t Frames() const { return frames_; }
  Series(const Series&) = delete;
  Series& operator=(const Series&) = delete;

  void Append(const void* data) {
    std::vector<hsize_t> size{frames_ + 1}, start{frames_}, count{1};
    for (hsize_t d : dims_) {
      size.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    Check(H5Dset_extent(id_, size.data()), "extend a dataset");
    ++frames_;
    if (empty_) return; // no bonds: the frame has no values
    const hid_t file = Check(H5Dget_space(id_), "get a data space");
    Check(H5Sselect_hyperslab(file, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          "select a frame");
    const hid_t memory = Check(H5Screate_simple(static_cast<int>(count.size()), count.data(),
                                                nullptr),
                               "create a memory space");
    Check(H5Dwrite(id_, type_, memory, file, H5P_DEFAULT, data), "write a frame");
    H5Sclose(memory);
    H5Sclose(file);
  }

private:
  hid_t id_ = -1, type_;
  std::vector<hsize_t> dims_;
  bool empty_ = false;
  hsize_t frames_ = 0;
};

// A one-dimensional dataset written at once.
void WriteArray(hid_t parent, const char* name, hid_t type, hsize_t n, const void* data,
                const std::string& units, const std::string& description) {
  const hid_t space = Check(H5Screate_simple(1, &n, nullptr), "create a data space");
  const hid_t dataset = Check(
      H5Dcreate2(parent, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      std::string("create the dataset ") + name);
  if (n > 0) Check(H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write data");
  Describe(dataset, units, description);
  H5Dclose(dataset);
  H5Sclose(space);
}

class SaveHDF5 final : public DEM::PlugIn {
public:
  // A run that did not finish (an error, a signal) leaves its frames in the .part file.
  ~SaveHDF5() override {
    if (file_ < 0) return;
    ReleaseSeries();
    H5Fclose(file_);
  }

  void ReadXml(const Util::XmlElement& element) override {
    fileName_ = ReadFilePrefix(element, attributeSpecs, "File");
    sensorsName_ = ReadString(element, attributeSpecs, "Sensors");
    level_ = ReadInt(element, attributeSpecs, "Compression");
    Require(level_ >= 0 && level_ <= 9, element, "Compression",
            "the deflate level must be in 0..9, not " + std::to_string(level_),
            "1 compresses nearly as well as 9 on positions; 0 disables compression");
  }

  void Init(DEM::ComputeProblem& problem) override {
    Paths(problem);
    file_ = Check(H5Fcreate((path_ + ".part").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                  "create '" + path_ + ".part'");
    StringAttribute(file_, "format", "GranOO HDF5 results 1 (docs/output-formats.md)");
    StringAttribute(file_, "input", problem.InputFile());
    StringAttribute(file_, "sample", problem.SampleFile());
  }

  // The frame count: a restart continues OutDir/<File>.part from it (flushed after each frame).
  void SaveState(DEM::StateRecord& state) const override {
    state.PutInteger("frames", time_ ? static_cast<std::int64_t>(time_->Frames()) : 0);
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    const std::int64_t frames = state.Integer("frames");
    if (frames == 0) return Init(problem); // no frame yet: the datasets come with the first
    Paths(problem);
    const std::string part = path_ + ".part";
    // A run stopped by a signal or an error closed its file and renamed it: continue that one.
    struct stat info {};
    if (::stat(part.c_str(), &info) != 0 && std::rename(path_.c_str(), part.c_str()) != 0)
      throw Util::Error("neither '" + part + "' nor '" + path_ + "' is there to continue", {},
                        "a restart continues the run's files: keep OutDir as the run left it");
    file_ = Check(H5Fopen(part.c_str(), H5F_ACC_RDWR, H5P_DEFAULT),
                  "open '" + part + "' to continue it (a restart continues the run's file)");
    const hsize_t f = static_cast<hsize_t>(frames);
    const hid_t d = H5T_NATIVE_DOUBLE;
    time_ = std::make_unique<Series>(file_, "time", d, f);
    iteration_ = std::make_unique<Series>(file_, "iteration", H5T_NATIVE_INT64, f);
    position_ = std::make_unique<Series>(file_, "elements/position", d, f);
    orientation_ = std::make_unique<Series>(file_, "elements/orientation", d, f);
    velocity_ = std::make_unique<Series>(file_, "elements/velocity", d, f);
    angularVelocity_ = std::make_unique<Series>(file_, "elements/angular_velocity", d, f);
    broken_ = std::make_unique<Series>(file_, "bonds/broken", H5T_NATIVE_UINT8, f);
    axialForce_ = std::make_unique<Series>(file_, "bonds/axial_force", d, f);
    buffer_.resize(4 * problem.Domain().ElementCount());
  }

  void Run(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    if (!time_) CreateDatasets(domain);
    const DEM::ElementArrays& e = domain.Elements();
    const DEM::BondArrays& b = domain.Bonds();
    time_->Append(&domain.time);
    iteration_->Append(&domain.iteration);
    position_->Append(Interleaved({&e.position.x, &e.position.y, &e.position.z}));
    orientation_->Append(Interleaved(
        {&e.orientation.w, &e.orientation.x, &e.orientation.y, &e.orientation.z}));
    velocity_->Append(Interleaved({&e.velocity.x, &e.velocity.y, &e.velocity.z}));
    angularVelocity_->Append(
        Interleaved({&e.angularVelocity.x, &e.angularVelocity.y, &e.angularVelocity.z}));
    broken_->Append(b.broken.data());
    axialForce_->Append(b.axialForce.data());
    errno = 0;
    Check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush the file");
  }

  // A frame uncompressed: position, orientation, velocity, angular velocity (13 doubles) per
  // element, broken flag and axial force (9 bytes) per bond; deflate only shrinks it.
  double OutputBytesPerRun(const DEM::ComputeProblem& problem) const override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    return 104. * static_cast<double>(domain.ElementCount()) +
           9. * static_cast<double>(domain.BondCount()) + 16.;
  }

  // The run is over: the sensors, then the file closed and renamed. The file is closed
  // whatever happens (a full disk may fail the sensors or the close); then it keeps its .part
  // name, with the frames written so far.
  void Finish(DEM::ComputeProblem&) override {
    ReleaseSeries();
    std::string failure;
    try {
      AddSensors();
    } catch (const std::exception& error) {
      failure = error.what();
    }
    const hid_t file = file_;
    file_ = -1;
    errno = 0;
    if (H5Fclose(file) < 0 && failure.empty())
      failure = "HDF5: cannot close the file" + Cause();
    if (!failure.empty())
      throw Util::Error(failure + "; its frames so far are in '" + path_ + ".part'");
    if (std::rename((path_ + ".part").c_str(), path_.c_str()) != 0)
      throw Util::Error("cannot rename '" + path_ + ".part' to '" + path_ + "'");
  }

  // Before the first frame the datasets do not exist yet: a removal then changes nothing (a
  // SaveHDF5 in PostProcessing writes the final state of a run that deleted elements).
  void ElementsRemoved(DEM::ComputeProblem&) override {
    if (time_)
      throw CannotFollowRemoval("SaveHDF5", "its datasets have one row per element; use SaveVTK "
                                            "or SaveDomain, or SaveHDF5 in PostProcessing");
  }

private:
  void Paths(const DEM::ComputeProblem& problem) {
    path_ = problem.OutputPath(fileName_);
    sensorsPath_ = problem.OutputPath(sensorsName_);
    start_ = std::time(nullptr);
    // HDF5 1.10's exit handler crashes on a file whose close failed (a full disk): without it
    // the process exits cleanly and the file keeps what its last successful flush wrote.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // errors become Util::Error, not stderr noise
  }

  // The static arrays and the frame series, sized by the domain of the first frame.
  void CreateDatasets(const DEM::DiscreteDomain& domain) {
    const hsize_t n = domain.ElementCount(), m = domain.BondCount();
    const hid_t elements = Group("elements"), bonds = Group("bonds");
    const DEM::ElementArrays& e = domain.Elements();
    const DEM::BondArrays& b = domain.Bonds();
    WriteArray(elements, "radius", H5T_NATIVE_DOUBLE, n, e.radius.data(), "m", "element radius");
    WriteArray(bonds, "first", H5T_NATIVE_UINT32, m, b.first.data(), "-",
               "index of the bond's first element");
    WriteArray(bonds, "second", H5T_NATIVE_UINT32, m, b.second.data(), "-",
               "index of the bond's second element");
    const hid_t d = H5T_NATIVE_DOUBLE;
    using Shape = std::vector<hsize_t>;
    time_ = std::make_unique<Series>(file_, "time", d, Shape{}, 0, "s", "time of each frame");
    iteration_ = std::make_unique<Series>(file_, "iteration", H5T_NATIVE_INT64, Shape{}, 0, "-",
                                          "iteration of each frame");
    position_ = std::make_unique<Series>(elements, "position", d, Shape{n, 3}, level_, "m",
                                         "element centre (frame, element, xyz), global frame");
    orientation_ = std::make_unique<Series>(
        elements, "orientation", d, Shape{n, 4}, level_, "-",
        "element orientation, unit quaternion (frame, element, w x y z), body to global frame");
    velocity_ = std::make_unique<Series>(elements, "velocity", d, Shape{n, 3}, level_, "m/s",
                                         "element velocity (frame, element, xyz)");
    angularVelocity_ =
        std::make_unique<Series>(elements, "angular_velocity", d, Shape{n, 3}, level_, "rad/s",
                                 "element angular velocity (frame, element, xyz), global frame");
    broken_ = std::make_unique<Series>(bonds, "broken", H5T_NATIVE_UINT8, Shape{m}, level_, "-",
                                       "1 once the bond has broken, else 0 (frame, bond)");
    axialForce_ = std::make_unique<Series>(
        bonds, "axial_force", d, Shape{m}, level_, "N",
        "axial force of the bond's last response, tension positive (frame, bond)");
    H5Gclose(elements);
    H5Gclose(bonds);
    buffer_.resize(4 * n);
  }

  hid_t Group(const char* name) {
    return Check(H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 std::string("create the group ") + name);
  }

  const double* Interleaved(std::initializer_list<const std::vector<double>*> components) {
    const std::size_t k = components.size();
    std::size_t c = 0;
    for (const std::vector<double>* component : components) {
      const std::size_t n = component->size();
      const double* v = component->data();
      for (std::size_t i = 0; i < n; ++i) buffer_[k * i + c] = v[i];
      ++c;
    }
    return buffer_.data();
  }

  // The columns of this run's sensor file as /sensors/<name> with their units.
  void AddSensors() {
    struct stat info {};
    if (::stat(sensorsPath_.c_str(), &info) != 0 || info.st_mtime + 2 < start_) return;
    std::ifstream in(sensorsPath_);
    std::string line;
    if (!std::getline(in, line)) return;
    std::vector<std::string> names, units;
    std::istringstream header(line);
    for (std::string column; std::getline(header, column, '\t');) {
      const auto bracket = column.find('[');
      names.push_back(column.substr(0, bracket));
      units.push_back(bracket == std::string::npos
                          ? "-"
                          : column.substr(bracket + 1, column.size() - bracket - 2));
    }
    std::vector<std::vector<double>> values(names.size());
    std::vector<double> row;
    while (std::getline(in, line)) {
      std::istringstream cells(line);
      row.clear();
      for (std::string cell; std::getline(cells, cell, '\t');)
        row.push_back(std::strtod(cell.c_str(), nullptr));
      if (row.size() != values.size()) break; // a partly written last row
      for (std::size_t c = 0; c < row.size(); ++c) values[c].push_back(row[c]);
    }
    if (H5Lexists(file_, "sensors", H5P_DEFAULT) > 0) // a restarted run's file: written again
      Check(H5Ldelete(file_, "sensors", H5P_DEFAULT), "replace /sensors");
    const hid_t sensors = Group("sensors");
    StringAttribute(sensors, "source", sensorsName_);
    for (std::size_t c = 0; c < names.size(); ++c)
      WriteArray(sensors, names[c].c_str(), H5T_NATIVE_DOUBLE, values[c].size(),
                 values[c].data(), units[c], "WriteSensors column " + names[c] + " (one row per "
                 "sensor output)");
    H5Gclose(sensors);
  }

  void ReleaseSeries() {
    for (auto* series : {&time_, &iteration_, &position_, &orientation_, &velocity_,
                         &angularVelocity_, &broken_, &axialForce_})
      series->reset();
  }

  std::string fileName_, sensorsName_, path_, sensorsPath_;
  int level_ = 1;
  std::time_t start_ = 0;
  hid_t file_ = -1;
  std::unique_ptr<Series> time_, iteration_, position_, orientation_, velocity_, angularVelocity_,
      broken_, axialForce_;
  std::vector<double> buffer_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SaveHDF5, "SaveHDF5", ({}),
                       "Appends a frame of the element and bond state to OutDir/<File> (HDF5, "
                       "with the run's sensors at the end)",
                       (attributeSpecs))

} // namespace Plugins
