// VTK XML unstructured grids (.vtu) and polydata (.vtp), through VTK's readers and writers.

#include "io/Formats.h"

#include "util/Text.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace bimesh::io {
namespace {

// Collects VTK's error and warning events instead of letting them go to its output window.
struct VtkMessages {
  std::string errors;
  vtkNew<vtkCallbackCommand> callback;
  VtkMessages() {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long event, void* client, void* data) {
      auto* self = static_cast<VtkMessages*>(client);
      if (event == vtkCommand::ErrorEvent && data) {
        std::string text = static_cast<const char*>(data);
        // VTK prefixes messages with the source location; the last line carries the reason.
        while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
        const auto nl = text.rfind('\n');
        if (nl != std::string::npos) text = text.substr(nl + 1);
        if (!self->errors.empty()) self->errors += "; ";
        self->errors += text;
      }
    });
  }
  void watch(vtkObject* o) {
    o->AddObserver(vtkCommand::ErrorEvent, callback);
    o->AddObserver(vtkCommand::WarningEvent, callback);
  }
};

const char* kMarkerArrays[] = {"marker", "region", "gmsh:physical", "medit:ref", "CellEntityIds", "tetgen:ref",
                               "MaterialIds"};

vtkDataArray* markerArray(vtkCellData* cd) {
  for (const char* name : kMarkerArrays) {
    if (vtkDataArray* a = cd->GetArray(name); a && a->GetNumberOfComponents() == 1) return a;
  }
  return nullptr;
}

}  // namespace

MeshArrays readVtkXml(const std::filesystem::path& path) {
  const std::string file = displayName(path);
  readWholeFile(path);  // clear messages for missing, empty or unreadable files
  VtkMessages messages;
  vtkSmartPointer<vtkPointSet> data;
  const std::string ext = util::lower(path.extension().string());
  if (ext == ".vtp") {
    vtkNew<vtkXMLPolyDataReader> reader;
    messages.watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    if (messages.errors.empty() && reader->GetErrorCode() == 0) data = reader->GetOutput();
  } else {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    messages.watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    if (messages.errors.empty() && reader->GetErrorCode() == 0) data = reader->GetOutput();
  }
  if (!data) failInput(file, "VTK could not read it" + (messages.errors.empty() ? std::string() : ": " + messages.errors));

  MeshArrays m;
  const vtkIdType np = data->GetNumberOfPoints();
  m.points.resize(std::size_t(np));
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    data->GetPoint(i, p);
    m.points[i] = Vec3(p[0], p[1], p[2]);
    checkFinite(m.points[i], std::size_t(i), file);
  }
  vtkDataArray* markers = markerArray(data->GetCellData());
  std::size_t skipped = 0;
  vtkNew<vtkIdList> ids;
  std::vector<std::int32_t> poly;
  const vtkIdType nc = data->GetNumberOfCells();
  for (vtkIdType c = 0; c < nc; ++c) {
    const int type = data->GetCellType(c);
    data->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    for (vtkIdType k = 0; k < n; ++k)
      if (ids->GetId(k) < 0 || ids->GetId(k) >= np) failInput(file, "cell " + std::to_string(c) + " refers to a point that does not exist");
    const std::int32_t marker = markers ? std::int32_t(markers->GetComponent(c, 0)) : 0;
    if ((type == VTK_TETRA && n == 4) || (type == VTK_QUADRATIC_TETRA && n == 10)) {
      m.tets.push_back({std::int32_t(ids->GetId(0)), std::int32_t(ids->GetId(1)), std::int32_t(ids->GetId(2)),
                        std::int32_t(ids->GetId(3))});
      if (markers) m.tetRegions.push_back(marker);
    } else if ((type == VTK_TRIANGLE && n == 3) || ((type == VTK_POLYGON || type == VTK_QUAD) && n >= 3)) {
      poly.resize(std::size_t(n));
      for (vtkIdType k = 0; k < n; ++k) poly[k] = std::int32_t(ids->GetId(k));
      const std::size_t before = m.triangles.size();
      fanTriangulate(poly, m.triangles);
      if (markers) m.triangleMarkers.resize(m.triangles.size(), marker);
      (void)before;
    } else if (type != VTK_VERTEX && type != VTK_POLY_VERTEX && type != VTK_LINE && type != VTK_POLY_LINE) {
      ++skipped;
    }
  }
  if (skipped) m.warnings.push_back(std::to_string(skipped) + " cells that are neither triangles nor tetrahedra were skipped");
  return m;
}

void writeVtkXml(const std::filesystem::path& path, const MeshArrays& m) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(m.points.size()));
  for (std::size_t i = 0; i < m.points.size(); ++i) points->SetPoint(vtkIdType(i), m.points[i].data());
  vtkNew<vtkIntArray> marker;
  marker->SetName("marker");
  const bool writeMarkers = !m.tetRegions.empty() || !m.triangleMarkers.empty();

  const std::string ext = util::lower(path.extension().string());
  VtkMessages messages;
  if (ext == ".vtp") {
    if (!m.tets.empty()) throw InputError(displayName(path) + ": a .vtp file holds surfaces; save tetrahedra as .vtu");
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    vtkNew<vtkCellArray> cells;
    for (const Triangle& t : m.triangles) {
      const vtkIdType ids[3] = {t[0], t[1], t[2]};
      cells->InsertNextCell(3, ids);
    }
    poly->SetPolys(cells);
    writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
      vtkNew<vtkXMLPolyDataWriter> writer;
      messages.watch(writer);
      writer->SetFileName(tmp.c_str());
      writer->SetInputData(poly);
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      if (!writer->Write() || !messages.errors.empty())
        throw Error(Error::Kind::Failure, "cannot write " + displayName(path) + ": " + messages.errors);
    });
    return;
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(vtkIdType(m.tets.size() + m.triangles.size()));
  for (std::size_t i = 0; i < m.tets.size(); ++i) {
    const Tet& t = m.tets[i];
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    if (writeMarkers) marker->InsertNextValue(m.tetRegions.empty() ? 1 : m.tetRegions[i]);
  }
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Triangle& t = m.triangles[i];
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
    if (writeMarkers) marker->InsertNextValue(m.triangleMarkers.empty() ? 1 : m.triangleMarkers[i]);
  }
  if (writeMarkers) grid->GetCellData()->AddArray(marker);
  writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    messages.watch(writer);
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    if (!writer->Write() || !messages.errors.empty())
      throw Error(Error::Kind::Failure, "cannot write " + displayName(path) + ": " + messages.errors);
  });
}

}  // namespace bimesh::io
