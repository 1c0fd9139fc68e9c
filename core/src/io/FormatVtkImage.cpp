// VTK image data: XML .vti through VTK's reader and writer, legacy STRUCTURED_POINTS .vtk
// through vtkStructuredPointsReader, and the bridge between vtkImageData and ImageVolume.

#include "io/VtkImageBridge.h"

#include "util/Text.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkStructuredPoints.h>
#include <vtkStructuredPointsReader.h>
#include <vtkType.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

namespace bimesh::io {

VtkErrors::VtkErrors() {
  callback_->SetClientData(this);
  callback_->SetCallback(&VtkErrors::onEvent);
}

void VtkErrors::watch(vtkObject* object, bool warningsAreErrors) {
  object->AddObserver(vtkCommand::ErrorEvent, callback_);
  if (warningsAreErrors) object->AddObserver(vtkCommand::WarningEvent, callback_);
}

void VtkErrors::onEvent(vtkObject*, unsigned long event, void* client, void* data) {
  auto* self = static_cast<VtkErrors*>(client);
  if ((event != vtkCommand::ErrorEvent && event != vtkCommand::WarningEvent) || !data) return;
  std::string text = static_cast<const char*>(data);
  // VTK prefixes messages with the source location; the last line carries the reason.
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const auto nl = text.rfind('\n');
  if (nl != std::string::npos) text = text.substr(nl + 1);
  if (!self->errors_.empty()) self->errors_ += "; ";
  self->errors_ += text;
}

namespace {

bool sampleTypeOfVtk(int vtkType, SampleType& type) {
  switch (vtkType) {
    case VTK_CHAR: case VTK_SIGNED_CHAR: type = SampleType::Int8; return true;
    case VTK_UNSIGNED_CHAR: type = SampleType::UInt8; return true;
    case VTK_SHORT: type = SampleType::Int16; return true;
    case VTK_UNSIGNED_SHORT: type = SampleType::UInt16; return true;
    case VTK_INT: type = SampleType::Int32; return true;
    case VTK_UNSIGNED_INT: type = SampleType::UInt32; return true;
    case VTK_LONG: type = sizeof(long) == 8 ? SampleType::Int64 : SampleType::Int32; return true;
    case VTK_UNSIGNED_LONG: type = sizeof(long) == 8 ? SampleType::UInt64 : SampleType::UInt32; return true;
    case VTK_LONG_LONG: case VTK_ID_TYPE: type = SampleType::Int64; return true;
    case VTK_UNSIGNED_LONG_LONG: type = SampleType::UInt64; return true;
    case VTK_FLOAT: type = SampleType::Float32; return true;
    case VTK_DOUBLE: type = SampleType::Float64; return true;
    default: return false;
  }
}

}  // namespace

ImageRead imageFromVtk(vtkImageData* data, const std::string& file) {
  ImageRead out;
  int extent[6];
  data->GetExtent(extent);
  const std::array<std::int64_t, 3> dims{extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1};
  vtkDataArray* scalars = data->GetPointData() ? data->GetPointData()->GetScalars() : nullptr;
  if (!scalars && data->GetPointData() && data->GetPointData()->GetNumberOfArrays() > 0)
    scalars = data->GetPointData()->GetArray(0);
  if (!scalars || dims[0] < 1 || dims[1] < 1 || dims[2] < 1) failInput(file, "the image holds no voxel values");
  if (scalars->GetNumberOfComponents() != 1)
    failInput(file, "the image has " + std::to_string(scalars->GetNumberOfComponents()) +
                        " values per voxel (colour or vectors); bimesh needs one (a grey-level or label image)");
  const std::size_t count = checkedVoxelCount(dims, file);
  if (std::size_t(scalars->GetNumberOfTuples()) != count)
    failInput(file, "the image has " + std::to_string(scalars->GetNumberOfTuples()) + " values for " + std::to_string(count) + " voxels");
  SampleType type;
  if (!sampleTypeOfVtk(scalars->GetDataType(), type))
    failInput(file, std::string("voxels of type ") + scalars->GetDataTypeAsString() + " are not supported");

  ImageVolume& im = out.image;
  im.dims = {int(dims[0]), int(dims[1]), int(dims[2])};
  im.voxels.resize(count);
  convertSamples(static_cast<const char*>(scalars->GetVoidPointer(0)), count, type, false, im.voxels.data());
  double spacing[3], origin[3];
  data->GetSpacing(spacing);
  data->GetOrigin(origin);
  Eigen::Matrix3d direction;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) direction(r, c) = data->GetDirectionMatrix()->GetElement(r, c);
  // Index (0, 0, 0) of the volume is the first point of the extent.
  const Vec3 first = Vec3(spacing[0] * extent[0], spacing[1] * extent[2], spacing[2] * extent[4]);
  setAffine(im, direction * Vec3(spacing[0], spacing[1], spacing[2]).asDiagonal(),
            Vec3(origin[0], origin[1], origin[2]) + direction * first, file);
  detectLabels(im, type);
  return out;
}

vtkSmartPointer<vtkImageData> vtkViewOf(const ImageVolume& image) {
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(image.dims[0], image.dims[1], image.dims[2]);
  data->SetSpacing(image.spacing.x(), image.spacing.y(), image.spacing.z());
  data->SetOrigin(image.origin.x(), image.origin.y(), image.origin.z());
  data->SetDirectionMatrix(image.direction(0, 0), image.direction(0, 1), image.direction(0, 2), image.direction(1, 0),
                           image.direction(1, 1), image.direction(1, 2), image.direction(2, 0), image.direction(2, 1),
                           image.direction(2, 2));
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  // VTK only reads the array; save = 1 keeps it from freeing memory it does not own.
  values->SetArray(const_cast<float*>(image.voxels.data()), vtkIdType(image.voxels.size()), 1);
  data->GetPointData()->SetScalars(values);
  return data;
}

ImageRead readVtkImageXml(const std::filesystem::path& path) {
  const std::string file = displayName(path);
  readWholeFile(path);  // clear messages for missing, empty or unreadable files
  VtkErrors errors;
  vtkNew<vtkXMLImageDataReader> reader;
  errors.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors.any() || reader->GetErrorCode() != 0 || !reader->GetOutput())
    failInput(file, "VTK could not read it" + (errors.any() ? ": " + errors.text() : std::string()));
  return imageFromVtk(reader->GetOutput(), file);
}

void writeVtkImageXml(const std::filesystem::path& path, const ImageVolume& image) {
  const std::string file = displayName(path);
  if (image.voxels.empty() || image.voxels.size() != image.voxelCount()) failInput(file, "the image has no voxels to write");
  vtkSmartPointer<vtkImageData> data = vtkViewOf(image);
  writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
    VtkErrors errors;
    vtkNew<vtkXMLImageDataWriter> writer;
    errors.watch(writer);
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    if (!writer->Write() || errors.any()) throw Error(Error::Kind::Failure, "cannot write " + file + ": " + errors.text());
  });
}

bool isVtkLegacyImage(std::string_view bytes) {
  // DATASET is on the fourth line; look a little further for files with odd titles.
  const std::string head = util::lower(bytes.substr(0, 512));
  const auto at = head.find("dataset");
  if (at == std::string::npos) return false;
  const auto rest = util::trim(std::string_view(head).substr(at + 7, 40));
  return util::startsWith(rest, "structured_points");
}

namespace {

// VTK's legacy reader only warns (through the global output window) when the point data ends
// before the declared count: check here that the scalars are all there.
void checkLegacyScalars(std::string_view bytes, const std::string& file) {
  const std::string text(bytes.substr(0, std::min<std::size_t>(bytes.size(), 4096)));
  const std::string lower = util::lower(text);
  const auto dims = lower.find("dimensions");
  const auto scalars = lower.find("scalars");
  if (dims == std::string::npos || scalars == std::string::npos) return;  // VTK reports these itself
  const std::vector<std::string_view> d = util::splitWhitespace(std::string_view(text).substr(dims + 10, 80));
  std::int64_t n[3];
  if (d.size() < 3 || !util::parseInt(d[0], n[0]) || !util::parseInt(d[1], n[1]) || !util::parseInt(d[2], n[2])) return;
  const std::size_t count = checkedVoxelCount({n[0], n[1], n[2]}, file);
  const std::vector<std::string_view> decl = util::splitWhitespace(std::string_view(lower).substr(scalars, 120));
  const auto lookup = lower.find("lookup_table", scalars);
  if (lookup == std::string::npos || decl.size() < 3) return;
  const auto dataStart = text.find('\n', lookup);
  if (dataStart == std::string::npos) failInput(file, "the point data ends before its values");
  const bool binary = lower.find("binary") < dims;
  std::size_t have = 0;
  if (binary) {
    const std::string_view type = decl[2];
    const std::size_t size = type == "double" || type == "long" ? 8 : type == "float" || type == "int" || type == "unsigned_int" ? 4
                             : type == "short" || type == "unsigned_short"                                                 ? 2
                                                                                                                           : 1;
    have = (bytes.size() - dataStart - 1) / size;
  } else {
    for (std::string_view t : util::splitWhitespace(bytes.substr(dataStart + 1))) {
      double v;
      if (!util::parseDouble(t, v)) break;
      if (++have >= count) break;
    }
  }
  if (have < count)
    failInput(file, "is truncated: the image has " + std::to_string(count) + " points but only " + std::to_string(have) +
                        " values follow");
}

}  // namespace

ImageRead readVtkLegacyImage(std::string_view bytes, const std::string& file) {
  checkLegacyScalars(bytes, file);
  VtkErrors errors;
  vtkNew<vtkStructuredPointsReader> reader;
  errors.watch(reader, true);  // it only warns when the data ends early
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes.data(), int(std::min<std::size_t>(bytes.size(), std::size_t(INT32_MAX))));
  if (bytes.size() > std::size_t(INT32_MAX)) failInput(file, "legacy VTK images over 2 GB are not supported; use .vti");
  reader->Update();
  vtkStructuredPoints* data = reader->GetOutput();
  if (errors.any() || !data)
    failInput(file, "VTK could not read the STRUCTURED_POINTS data" + (errors.any() ? ": " + errors.text() : std::string()));
  return imageFromVtk(data, file);
}

}  // namespace bimesh::io
