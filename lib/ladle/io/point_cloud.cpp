// SPDX-License-Identifier: MIT
#include "ladle/io/point_cloud.hpp"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "ladle/core/atomic_file.hpp"
#include "ladle/core/error.hpp"

namespace ladle {
namespace {

PointField& add_to(std::deque<PointField>& fields, const std::string& name, int components, bool integer) {
  for (auto& f : fields)
    if (f.name == name) {
      f.components = components;
      f.integer = integer;
      return f;
    }
  fields.push_back(PointField{name, components, integer, {}});
  return fields.back();
}

const PointField* find_in(const std::deque<PointField>& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

vtkSmartPointer<vtkDataArray> to_vtk(const PointField& f, Index n) {
  vtkSmartPointer<vtkDataArray> a;
  if (f.integer)
    a = vtkSmartPointer<vtkIntArray>::New();
  else
    a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(f.name.c_str());
  a->SetNumberOfComponents(f.components);
  a->SetNumberOfTuples(n);
  if (static_cast<Index>(f.values.size()) != n * f.components)
    throw std::logic_error("field " + f.name + " has " + std::to_string(f.values.size()) + " values for " +
                           std::to_string(n) + " points");
  if (f.integer) {
    auto* ia = vtkIntArray::SafeDownCast(a);
    for (Index i = 0; i < n * f.components; ++i) ia->SetValue(i, static_cast<int>(f.values[static_cast<size_t>(i)]));
  } else {
    auto* da = vtkDoubleArray::SafeDownCast(a);
    for (Index i = 0; i < n * f.components; ++i) da->SetValue(i, f.values[static_cast<size_t>(i)]);
  }
  return a;
}

void from_vtk(vtkDataArray* a, std::deque<PointField>& fields) {
  if (!a || !a->GetName()) return;
  PointField f;
  f.name = a->GetName();
  f.components = a->GetNumberOfComponents();
  f.integer = a->IsA("vtkIntArray") || a->IsA("vtkUnsignedCharArray") || a->IsA("vtkLongLongArray");
  Index n = a->GetNumberOfTuples() * f.components;
  f.values.resize(static_cast<size_t>(n));
  for (Index i = 0; i < a->GetNumberOfTuples(); ++i)
    for (int c = 0; c < f.components; ++c) f.values[static_cast<size_t>(i * f.components + c)] = a->GetComponent(i, c);
  fields.push_back(std::move(f));
}

void put_metadata(vtkFieldData* fd, const std::map<std::string, std::string>& meta) {
  std::map<std::string, std::string> all = meta;
  all["ladle_format_version"] = std::to_string(kFormatVersion);
  for (const auto& [k, v] : all) {
    vtkNew<vtkStringArray> s;
    s->SetName(k.c_str());
    s->InsertNextValue(v);
    fd->AddArray(s);
  }
}

std::map<std::string, std::string> get_metadata(vtkFieldData* fd, const std::filesystem::path& path) {
  std::map<std::string, std::string> meta;
  if (fd)
    for (int k = 0; k < fd->GetNumberOfArrays(); ++k) {
      auto* s = vtkStringArray::SafeDownCast(fd->GetAbstractArray(k));
      if (s && s->GetName() && s->GetNumberOfValues() > 0) meta[s->GetName()] = s->GetValue(0);
    }
  auto it = meta.find("ladle_format_version");
  if (it == meta.end())
    throw InputError(path.string(), "FieldData", "no ladle_format_version: not written by Ladle");
  if (it->second != std::to_string(kFormatVersion))
    throw InputError(path.string(), "FieldData",
                     "ladle_format_version " + it->second + ", this build reads " + std::to_string(kFormatVersion));
  meta.erase(it);
  return meta;
}

/// While a reader runs, VTK's own messages (several lines each, on stderr) are swallowed and
/// counted: a file VTK cannot parse becomes one InputError instead.
class QuietOutputWindow : public vtkOutputWindow {
 public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow)

 public:
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char*) override { ++errors; }
  int errors = 0;
};
vtkStandardNewMacro(QuietOutputWindow)

/// Installs the quiet window for one read (the readers run on the main thread only).
class QuietVtk {
 public:
  QuietVtk() : previous_(vtkOutputWindow::GetInstance()), verbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(quiet_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);  // VTK 9 also logs errors on its own
  }
  ~QuietVtk() {
    vtkLogger::SetStderrVerbosity(verbosity_);
    vtkOutputWindow::SetInstance(previous_);
  }
  QuietVtk(const QuietVtk&) = delete;
  QuietVtk& operator=(const QuietVtk&) = delete;
  bool failed() const { return quiet_->errors > 0; }

 private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkLogger::Verbosity verbosity_;
  vtkNew<QuietOutputWindow> quiet_;
};

void require_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string(), "", "file not found (run the previous stage first?)");
}

}  // namespace

PointField& PointCloud::add_field(const std::string& name, int components, bool integer) {
  return add_to(fields, name, components, integer);
}
const PointField* PointCloud::find(const std::string& name) const { return find_in(fields, name); }
const PointField& PointCloud::require(const std::string& name, int components, const std::string& file) const {
  const PointField* f = find(name);
  if (!f) throw InputError(file, "point data", "missing field '" + name + "'");
  if (f->components != components)
    throw InputError(file, "point data", "field '" + name + "' has " + std::to_string(f->components) +
                                             " components, expected " + std::to_string(components));
  return *f;
}
PointField& ImageGrid::add_field(const std::string& name, int components, bool integer) {
  return add_to(fields, name, components, integer);
}
const PointField* ImageGrid::find(const std::string& name) const { return find_in(fields, name); }

void write_vtp(const std::filesystem::path& path, const PointCloud& cloud) {
  const Index n = static_cast<Index>(cloud.points.size());
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  for (Index i = 0; i < n; ++i) {
    const Vec3& p = cloud.points[static_cast<size_t>(i)];
    pts->SetPoint(i, p.x(), p.y(), p.z());
  }
  poly->SetPoints(pts);
  // One vertex cell per point so ParaView draws them without a Glyph filter.
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(n, n);
  for (Index i = 0; i < n; ++i) {
    vtkIdType id = i;
    verts->InsertNextCell(1, &id);
  }
  poly->SetVerts(verts);
  for (const auto& f : cloud.fields) poly->GetPointData()->AddArray(to_vtk(f, n));
  put_metadata(poly->GetFieldData(), cloud.metadata);
  write_atomically(path, [&](const std::filesystem::path& temp) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(temp.c_str());
    w->SetInputData(poly);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    if (w->Write() != 1) throw std::runtime_error("cannot write " + path.string() + " (disk full?)");
  });
}

PointCloud read_vtp(const std::filesystem::path& path) {
  require_file(path);
  vtkNew<vtkXMLPolyDataReader> r;
  QuietVtk quiet;
  if (!r->CanReadFile(path.c_str())) throw InputError(path.string(), "", "not a VTK PolyData file (.vtp)");
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* poly = r->GetOutput();
  if (!poly || r->GetErrorCode() != 0 || quiet.failed()) throw InputError(path.string(), "", "not a readable VTK PolyData file");
  PointCloud cloud;
  cloud.metadata = get_metadata(poly->GetFieldData(), path);
  const Index n = poly->GetNumberOfPoints();
  cloud.points.resize(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    cloud.points[static_cast<size_t>(i)] = Vec3(p[0], p[1], p[2]);
  }
  vtkPointData* pd = poly->GetPointData();
  for (int k = 0; k < pd->GetNumberOfArrays(); ++k) from_vtk(pd->GetArray(k), cloud.fields);
  return cloud;
}

void write_vti(const std::filesystem::path& path, const ImageGrid& grid) {
  vtkNew<vtkImageData> img;
  // Cell data: the point extent is one more than the cell count in each direction.
  img->SetDimensions(grid.cells[0] + 1, grid.cells[1] + 1, grid.cells[2] == 1 ? 1 : grid.cells[2] + 1);
  img->SetSpacing(grid.spacing, grid.spacing, grid.spacing);
  img->SetOrigin(grid.origin.x(), grid.origin.y(), grid.origin.z());
  for (const auto& f : grid.fields) img->GetCellData()->AddArray(to_vtk(f, grid.n_cells()));
  put_metadata(img->GetFieldData(), grid.metadata);
  write_atomically(path, [&](const std::filesystem::path& temp) {
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetFileName(temp.c_str());
    w->SetInputData(img);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    if (w->Write() != 1) throw std::runtime_error("cannot write " + path.string() + " (disk full?)");
  });
}

ImageGrid read_vti(const std::filesystem::path& path) {
  require_file(path);
  vtkNew<vtkXMLImageDataReader> r;
  QuietVtk quiet;
  if (!r->CanReadFile(path.c_str())) throw InputError(path.string(), "", "not a VTK ImageData file (.vti)");
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  if (!img || r->GetErrorCode() != 0 || quiet.failed()) throw InputError(path.string(), "", "not a readable VTK ImageData file");
  ImageGrid g;
  g.metadata = get_metadata(img->GetFieldData(), path);
  int dims[3];
  img->GetDimensions(dims);
  double sp[3], org[3];
  img->GetSpacing(sp);
  img->GetOrigin(org);
  g.cells = {std::max(dims[0] - 1, 1), std::max(dims[1] - 1, 1), std::max(dims[2] - 1, 1)};
  g.spacing = sp[0];
  g.origin = Vec3(org[0], org[1], org[2]);
  vtkCellData* cd = img->GetCellData();
  for (int k = 0; k < cd->GetNumberOfArrays(); ++k) from_vtk(cd->GetArray(k), g.fields);
  return g;
}

void write_pvd(const std::filesystem::path& path, const std::vector<std::pair<double, std::string>>& entries) {
  std::ostringstream o;
  o.precision(10);
  o << "<?xml version=\"1.0\"?>\n<!-- ladle_format_version " << kFormatVersion << " -->\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& [t, file] : entries)
    o << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path, o.str());
}

std::vector<std::pair<double, std::filesystem::path>> read_pvd(const std::filesystem::path& path) {
  require_file(path);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  std::vector<std::pair<double, std::filesystem::path>> out;
  std::regex re("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    double t = std::stod((*it)[1].str());
    out.emplace_back(t, path.parent_path() / (*it)[2].str());
  }
  return out;
}

}  // namespace ladle
