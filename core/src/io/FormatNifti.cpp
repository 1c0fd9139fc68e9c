// NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through VTK's reader and writer. The header is checked
// here first (VTK would allocate whatever a corrupt header asks for), and the world coordinates
// come from the sform, else the qform (NIfTI's RAS+ millimetres), as VTK's matrices give them.

#include "io/VtkImageBridge.h"

#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkUnsignedCharArray.h>

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>

namespace bimesh::io {
namespace {

// The first bytes of the file, decompressed when it is gzip (gzread passes plain files through).
std::string headBytes(const std::filesystem::path& path, std::size_t n) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) failInput(displayName(path), "cannot be opened");
  std::string out(n, '\0');
  const int got = gzread(f, out.data(), unsigned(n));
  gzclose(f);
  out.resize(got > 0 ? std::size_t(got) : 0);
  return out;
}

template <class T>
T get(const std::string& h, std::size_t offset, bool swap) {
  char buf[sizeof(T)];
  std::memcpy(buf, h.data() + offset, sizeof(T));
  if (swap) std::reverse(buf, buf + sizeof(T));
  T v;
  std::memcpy(&v, buf, sizeof(T));
  return v;
}

struct HeaderCheck {
  std::uint64_t voxOffset = 0;
  std::uint64_t volumeBytes = 0;  // of the first 3D volume
  int timePoints = 1;
};

// Checks what VTK will rely on: header size, dimensions, data type, and that the file can hold them.
HeaderCheck checkHeader(const std::filesystem::path& path, const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) failInput(file, "is a folder, not a file");
  const auto fileSize = std::filesystem::file_size(path, ec);
  if (ec) failInput(file, "no such file");
  if (fileSize == 0) failInput(file, "is empty");
  const std::string h = headBytes(path, 544);
  if (h.size() < 348) failInput(file, "is too short for a NIfTI header (" + std::to_string(h.size()) + " bytes, at least 348 needed)");
  const std::int32_t size = get<std::int32_t>(h, 0, false);
  const std::int32_t swapped = get<std::int32_t>(h, 0, true);
  const bool swap = size != 348 && size != 540;
  const std::int32_t headerSize = swap ? swapped : size;
  if (headerSize != 348 && headerSize != 540) failInput(file, "not a NIfTI file: the header size field is neither 348 nor 540");
  if (headerSize == 540 && h.size() < 540) failInput(file, "is too short for a NIfTI-2 header");
  const bool v2 = headerSize == 540;
  std::array<std::int64_t, 8> dim{};
  for (int i = 0; i < 8; ++i)
    dim[i] = v2 ? get<std::int64_t>(h, 16 + 8 * i, swap) : get<std::int16_t>(h, 40 + 2 * i, swap);
  const int datatype = v2 ? get<std::int16_t>(h, 12, swap) : get<std::int16_t>(h, 70, swap);
  const double voxOffset = v2 ? double(get<std::int64_t>(h, 168, swap)) : double(get<float>(h, 108, swap));
  if (dim[0] < 1 || dim[0] > 7) failInput(file, "the header's dimension count dim[0] = " + std::to_string(dim[0]) + " is not 1 to 7");
  for (int i = 1; i <= dim[0]; ++i)
    if (dim[i] < 1) failInput(file, "the header's size dim[" + std::to_string(i) + "] = " + std::to_string(dim[i]) + " is not positive");
  std::size_t bytesPerVoxel = 0;
  switch (datatype) {
    case 2: case 256: bytesPerVoxel = 1; break;      // uint8, int8
    case 4: case 512: bytesPerVoxel = 2; break;      // int16, uint16
    case 8: case 16: case 768: bytesPerVoxel = 4; break;  // int32, float32, uint32
    case 64: case 1024: case 1280: bytesPerVoxel = 8; break;  // float64, int64, uint64
    case 32: case 128: case 1792: case 2304: case 1536: case 2048:
      failInput(file, "NIfTI data type " + std::to_string(datatype) + " has several values per voxel (complex or colour); "
                      "bimesh needs one");
    default: failInput(file, "unknown NIfTI data type " + std::to_string(datatype));
  }
  const std::size_t count = checkedVoxelCount({dim[1], dim[0] >= 2 ? dim[2] : 1, dim[0] >= 3 ? dim[3] : 1}, file);
  HeaderCheck c;
  c.voxOffset = voxOffset >= double(headerSize) ? std::uint64_t(voxOffset) : std::uint64_t(headerSize);
  c.volumeBytes = std::uint64_t(count) * bytesPerVoxel;
  c.timePoints = dim[0] >= 4 ? int(std::min<std::int64_t>(dim[4], INT32_MAX)) : 1;
  const std::uint64_t needed = c.voxOffset + c.volumeBytes;
  const bool gz = h.size() >= 2 && fileSize >= 18 && [&] {
    std::ifstream in(path, std::ios::binary);
    unsigned char magic[2] = {};
    in.read(reinterpret_cast<char*>(magic), 2);
    return magic[0] == 0x1f && magic[1] == 0x8b;
  }();
  if (!gz && fileSize < needed)
    failInput(file, "is truncated: the header's " + std::to_string(count) + " voxels need " + std::to_string(needed) +
                        " bytes, the file has " + std::to_string(fileSize));
  if (gz && needed < (std::uint64_t(1) << 32)) {
    // The gzip trailer holds the uncompressed size (modulo 2^32).
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(fileSize - 4));
    unsigned char t[4] = {};
    in.read(reinterpret_cast<char*>(t), 4);
    const std::uint32_t isize = t[0] | (t[1] << 8) | (t[2] << 16) | (std::uint32_t(t[3]) << 24);
    if (isize < needed)
      failInput(file, "is truncated or corrupt: the header's " + std::to_string(count) + " voxels need " + std::to_string(needed) +
                          " bytes, the compressed file holds " + std::to_string(isize));
  }
  return c;
}

std::string unitOf(int xyztUnits) {
  switch (xyztUnits & 7) {
    case 1: return "m";
    case 3: return "µm";
    default: return "mm";  // 2, or unknown: NIfTI readers assume millimetres
  }
}

}  // namespace

ImageRead readNifti(const std::filesystem::path& path) {
  const std::string file = displayName(path);
  const HeaderCheck check = checkHeader(path, file);
  VtkErrors errors;
  vtkNew<vtkNIFTIImageReader> reader;
  errors.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors.any() || reader->GetErrorCode() != 0 || !reader->GetOutput())
    failInput(file, "VTK could not read it" + (errors.any() ? ": " + errors.text() : std::string()));
  ImageRead out = imageFromVtk(reader->GetOutput(), file);
  ImageVolume& im = out.image;
  if (check.timePoints > 1)
    out.warnings.push_back("the file holds " + std::to_string(check.timePoints) + " volumes; only the first was read");

  // VTK's matrix maps its data coordinates (spacing * index, origin 0) to NIfTI world.
  vtkMatrix4x4* m = reader->GetSFormMatrix() ? reader->GetSFormMatrix() : reader->GetQFormMatrix();
  if (m) {
    Eigen::Matrix3d linear;
    Vec3 translation;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) linear(r, c) = m->GetElement(r, c);
      translation[r] = m->GetElement(r, 3);
    }
    const Eigen::Matrix3d dataToIndex = im.direction * im.spacing.asDiagonal();
    setAffine(im, linear * dataToIndex, linear * im.origin + translation, file);
  } else {
    out.warnings.push_back("the header has no orientation (qform and sform codes are 0); only the voxel size is used");
  }

  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  const double slope = reader->GetRescaleSlope(), intercept = reader->GetRescaleIntercept();
  const bool rescale = std::isfinite(slope) && std::isfinite(intercept) && slope != 0 && (slope != 1 || intercept != 0);
  if (rescale) {
    for (float& v : im.voxels) v = float(v * slope + intercept);
    im.isLabelImage = false;
  }
  if (header && header->GetIntentCode() == vtkNIFTIImageHeader::IntentLabel) im.isLabelImage = true;
  im.unit = unitOf(header ? header->GetXYZTUnits() : 0);
  return out;
}

void writeNifti(const std::filesystem::path& path, const ImageVolume& image) {
  const std::string file = displayName(path);
  if (image.voxels.empty() || image.voxels.size() != image.voxelCount()) failInput(file, "the image has no voxels to write");
  // VTK writes data coordinates (spacing * index) mapped through the sform: origin and
  // direction go into the matrix.
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(image.dims[0], image.dims[1], image.dims[2]);
  data->SetSpacing(image.spacing.x(), image.spacing.y(), image.spacing.z());
  const std::size_t n = image.voxels.size();
  // Label images keep integer voxels (and the label intent), so they read back as labels.
  if (image.isLabelImage && fitsInteger(image, 0, 255)) {
    vtkNew<vtkUnsignedCharArray> values;
    values->SetNumberOfTuples(vtkIdType(n));
    for (std::size_t i = 0; i < n; ++i) values->SetValue(vtkIdType(i), static_cast<unsigned char>(image.voxels[i]));
    data->GetPointData()->SetScalars(values);
  } else if (image.isLabelImage && fitsInteger(image, -32768, 32767)) {
    vtkNew<vtkShortArray> values;
    values->SetNumberOfTuples(vtkIdType(n));
    for (std::size_t i = 0; i < n; ++i) values->SetValue(vtkIdType(i), static_cast<short>(image.voxels[i]));
    data->GetPointData()->SetScalars(values);
  } else {
    data->GetPointData()->SetScalars(vtkViewOf(image)->GetPointData()->GetScalars());
  }
  vtkNew<vtkMatrix4x4> m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m->SetElement(r, c, image.direction(r, c));
    m->SetElement(r, 3, image.origin[r]);
  }
  const bool rigid = (image.direction.transpose() * image.direction - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                     image.direction.determinant() > 0;
  vtkNew<vtkNIFTIImageHeader> header;
  header->SetIntentCode(image.isLabelImage ? vtkNIFTIImageHeader::IntentLabel : vtkNIFTIImageHeader::IntentNone);
  header->SetXYZTUnits(image.unit == "µm" ? 3 : image.unit == "m" ? 1 : 2);
  writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
    // VTK chooses compression by the file name: keep .gz at the end of the temporary name.
    const bool gz = path.extension() == ".gz";
    const std::filesystem::path target = gz ? std::filesystem::path(tmp.string() + ".nii.gz") : std::filesystem::path(tmp.string() + ".nii");
    VtkErrors errors;
    vtkNew<vtkNIFTIImageWriter> writer;
    errors.watch(writer);
    writer->SetFileName(target.c_str());
    writer->SetInputData(data);
    writer->SetNIFTIHeader(header);
    writer->SetSFormMatrix(m);
    if (rigid) writer->SetQFormMatrix(m);
    writer->SetDescription("written by bimesh");
    writer->Write();
    std::error_code ec;
    if (errors.any() || !std::filesystem::exists(target, ec)) {
      std::filesystem::remove(target, ec);
      throw Error(Error::Kind::Failure, "cannot write " + file + ": " + errors.text());
    }
    std::filesystem::rename(target, tmp, ec);
    if (ec) throw Error(Error::Kind::Failure, "cannot write " + file + ": " + ec.message());
  });
}

}  // namespace bimesh::io
