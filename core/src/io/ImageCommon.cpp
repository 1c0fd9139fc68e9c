// Sample conversion, geometry and label detection shared by the image readers, and the choice
// of reader for a folder of slices.

#include "io/ImageFormats.h"

#include "util/Text.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace bimesh::io {

std::size_t sampleSize(SampleType type) {
  switch (type) {
    case SampleType::Int8: case SampleType::UInt8: return 1;
    case SampleType::Int16: case SampleType::UInt16: case SampleType::Float16: return 2;
    case SampleType::Int32: case SampleType::UInt32: case SampleType::Float32: return 4;
    case SampleType::Int64: case SampleType::UInt64: case SampleType::Float64: return 8;
  }
  return 1;
}

const char* sampleName(SampleType type) {
  switch (type) {
    case SampleType::Int8: return "int8";
    case SampleType::UInt8: return "uint8";
    case SampleType::Int16: return "int16";
    case SampleType::UInt16: return "uint16";
    case SampleType::Int32: return "int32";
    case SampleType::UInt32: return "uint32";
    case SampleType::Int64: return "int64";
    case SampleType::UInt64: return "uint64";
    case SampleType::Float16: return "float16";
    case SampleType::Float32: return "float32";
    case SampleType::Float64: return "float64";
  }
  return "?";
}

bool isIntegerSample(SampleType type) {
  return type != SampleType::Float16 && type != SampleType::Float32 && type != SampleType::Float64;
}

namespace {

float halfToFloat(std::uint16_t h) {
  const std::uint32_t sign = std::uint32_t(h & 0x8000u) << 16;
  std::uint32_t exponent = (h >> 10) & 0x1f;
  std::uint32_t mantissa = h & 0x3ffu;
  std::uint32_t bits;
  if (exponent == 0x1f) {
    bits = sign | 0x7f800000u | (mantissa << 13);  // inf or NaN
  } else if (exponent != 0) {
    bits = sign | ((exponent + 112) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    bits = sign;
  } else {  // subnormal: normalise
    exponent = 113;
    while (!(mantissa & 0x400u)) {
      mantissa <<= 1;
      --exponent;
    }
    bits = sign | (exponent << 23) | ((mantissa & 0x3ffu) << 13);
  }
  return std::bit_cast<float>(bits);
}

template <class T>
void convertAs(const char* src, std::size_t count, bool swap, float* dst) {
  for (std::size_t i = 0; i < count; ++i) {
    char buf[sizeof(T)];
    std::memcpy(buf, src + i * sizeof(T), sizeof(T));
    if (swap) std::reverse(buf, buf + sizeof(T));
    T v;
    std::memcpy(&v, buf, sizeof(T));
    dst[i] = float(v);
  }
}

void convertHalf(const char* src, std::size_t count, bool swap, float* dst) {
  for (std::size_t i = 0; i < count; ++i) {
    unsigned char b[2] = {static_cast<unsigned char>(src[2 * i]), static_cast<unsigned char>(src[2 * i + 1])};
    if (swap) std::swap(b[0], b[1]);
    dst[i] = halfToFloat(std::uint16_t(b[0] | (b[1] << 8)));
  }
}

}  // namespace

void convertSamples(const char* src, std::size_t count, SampleType type, bool swapBytes, float* dst) {
  switch (type) {
    case SampleType::Int8: return convertAs<std::int8_t>(src, count, false, dst);
    case SampleType::UInt8: return convertAs<std::uint8_t>(src, count, false, dst);
    case SampleType::Int16: return convertAs<std::int16_t>(src, count, swapBytes, dst);
    case SampleType::UInt16: return convertAs<std::uint16_t>(src, count, swapBytes, dst);
    case SampleType::Int32: return convertAs<std::int32_t>(src, count, swapBytes, dst);
    case SampleType::UInt32: return convertAs<std::uint32_t>(src, count, swapBytes, dst);
    case SampleType::Int64: return convertAs<std::int64_t>(src, count, swapBytes, dst);
    case SampleType::UInt64: return convertAs<std::uint64_t>(src, count, swapBytes, dst);
    case SampleType::Float16: return convertHalf(src, count, swapBytes, dst);
    case SampleType::Float32: return convertAs<float>(src, count, swapBytes, dst);
    case SampleType::Float64: return convertAs<double>(src, count, swapBytes, dst);
  }
}

std::size_t checkedVoxelCount(const std::array<std::int64_t, 3>& dims, const std::string& file) {
  for (int a = 0; a < 3; ++a)
    if (dims[a] < 1)
      failInput(file, "the image size " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                          std::to_string(dims[2]) + " has a side that is not positive");
  constexpr std::int64_t kMaxSide = 1 << 16;
  constexpr double kMaxVoxels = 1ull << 34;  // 64 GB of floats: no real image is bigger
  const double count = double(dims[0]) * double(dims[1]) * double(dims[2]);
  if (dims[0] > kMaxSide || dims[1] > kMaxSide || dims[2] > kMaxSide || count > kMaxVoxels)
    failInput(file, "the image size " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                        std::to_string(dims[2]) + " is beyond any real image (corrupt header?)");
  return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]);
}

void setAffine(ImageVolume& image, const Eigen::Matrix3d& linear, const Vec3& translation, const std::string& file) {
  if (!linear.allFinite() || !translation.allFinite()) failInput(file, "the orientation or origin is not a finite number");
  for (int a = 0; a < 3; ++a) {
    const double length = linear.col(a).norm();
    if (!(length > 0)) failInput(file, "the voxel size along axis " + std::to_string(a + 1) + " is zero");
    image.spacing[a] = length;
    image.direction.col(a) = linear.col(a) / length;
  }
  if (std::abs(image.direction.determinant()) < 1e-6) failInput(file, "the orientation matrix is singular");
  image.origin = translation;
}

void detectLabels(ImageVolume& image, SampleType type) {
  image.isLabelImage = false;
  if (!isIntegerSample(type) || image.voxels.empty()) return;
  constexpr std::size_t kMaxLabels = 64;
  std::vector<float> seen;
  float last = std::numeric_limits<float>::quiet_NaN();
  for (float v : image.voxels) {
    if (v == last) continue;
    last = v;
    if (v < 0) return;
    if (std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
    if (seen.size() == kMaxLabels) return;
    seen.push_back(v);
  }
  image.isLabelImage = true;
}

bool fitsInteger(const ImageVolume& image, double lo, double hi) {
  for (float v : image.voxels)
    if (!(v >= lo && v <= hi) || v != std::nearbyint(v)) return false;
  return true;
}

ImageRead readImageFolder(const std::filesystem::path& folder, std::string& formatName) {
  const std::string name = displayName(folder);
  std::vector<std::filesystem::path> dicom, tiff;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = util::lower(entry.path().extension().string());
    if (ext == ".tif" || ext == ".tiff") tiff.push_back(entry.path());
    else if (ext == ".dcm" || ext == ".ima" || ext.empty()) dicom.push_back(entry.path());
  }
  if (ec) failInput(name, "the folder cannot be listed: " + ec.message());
  std::sort(dicom.begin(), dicom.end());
  std::sort(tiff.begin(), tiff.end());
  if (!dicom.empty() && dicom.size() >= tiff.size()) {
    formatName = "DICOM series";
    return readDicomSeries(dicom, name);
  }
  if (!tiff.empty()) {
    formatName = "TIFF slices";
    return readTiffSlices(tiff, name);
  }
  failInput(name, "is a folder without DICOM (.dcm) or TIFF (.tif) slices");
}

}  // namespace bimesh::io
