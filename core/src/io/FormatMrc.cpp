// MRC2014 / CCP4 density maps (.mrc .map .ccp4), read and written without VTK (it has no
// reader for them). The data is read (float maps) or streamed and converted (other modes) from the
// file into the voxels, so reading a map takes no more memory than the map. Geometry: voxel size = cell length / sampling (MX, MY, MZ);
// MAPC/MAPR/MAPS give the crystal axis of columns, rows and sections, which becomes the
// direction matrix (no reordering of the data); non-orthogonal cells become skewed axes; the
// origin is the header's ORIGIN when set, else the start indices (NXSTART...) times the voxel size.

#include "io/ImageFormats.h"

#include "geometry/HugePages.h"

#include <bimesh/core/Error.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>

namespace bimesh::io {
namespace {

constexpr std::size_t kHeaderSize = 1024;
constexpr std::int32_t kImodStamp = 1146047817;  // IMOD marks its headers with this in word 39

struct Header {
  std::array<std::int32_t, 3> n{};        // columns, rows, sections
  std::int32_t mode = 0;
  std::array<std::int32_t, 3> start{};    // first column, row, section
  std::array<std::int32_t, 3> sampling{}; // MX, MY, MZ
  std::array<float, 3> cell{};            // lengths along X, Y, Z (Å)
  std::array<float, 3> angles{};          // alpha, beta, gamma (degrees)
  std::array<std::int32_t, 3> axisOrder{};  // MAPC, MAPR, MAPS (1 = X)
  float dmin = 0, dmax = 0, dmean = 0, rms = 0;
  std::int32_t extendedBytes = 0;         // NSYMBT
  std::array<float, 3> origin{};
  bool signedBytes = true;
  bool bigEndian = false;
};

template <class T>
T field(const char* header, std::size_t offset, bool bigEndian) {
  char buf[sizeof(T)];
  std::memcpy(buf, header + offset, sizeof(T));
  if (bigEndian) std::reverse(buf, buf + sizeof(T));
  T v;
  std::memcpy(&v, buf, sizeof(T));
  return v;
}

bool knownMode(std::int32_t mode) { return mode >= 0 && (mode <= 4 || mode == 6 || mode == 12 || mode == 101); }

bool plausible(const char* h, bool bigEndian) {
  const auto mode = field<std::int32_t>(h, 12, bigEndian);
  for (int a = 0; a < 3; ++a) {
    const auto n = field<std::int32_t>(h, 4 * a, bigEndian);
    if (n < 1 || n > (1 << 20)) return false;
  }
  return knownMode(mode);
}

Header parseHeader(const char* h, const std::string& file, std::vector<std::string>& warnings) {
  Header hd;
  // Machine stamp: 0x44 0x44 (or 0x44 0x41) little endian, 0x11 0x11 big endian. Old files have
  // none; then the byte order in which the sizes and mode make sense is taken.
  const auto stamp = static_cast<unsigned char>(h[212]);
  if (stamp == 0x44) hd.bigEndian = false;
  else if (stamp == 0x11) hd.bigEndian = true;
  else if (plausible(h, false)) hd.bigEndian = false;
  else if (plausible(h, true)) hd.bigEndian = true;
  else failInput(file, "not an MRC/CCP4 map: the header's sizes and mode make no sense in either byte order");
  const bool be = hd.bigEndian;
  for (int a = 0; a < 3; ++a) {
    hd.n[a] = field<std::int32_t>(h, 4 * a, be);
    hd.start[a] = field<std::int32_t>(h, 16 + 4 * a, be);
    hd.sampling[a] = field<std::int32_t>(h, 28 + 4 * a, be);
    hd.cell[a] = field<float>(h, 40 + 4 * a, be);
    hd.angles[a] = field<float>(h, 52 + 4 * a, be);
    hd.axisOrder[a] = field<std::int32_t>(h, 64 + 4 * a, be);
    hd.origin[a] = field<float>(h, 196 + 4 * a, be);
  }
  hd.mode = field<std::int32_t>(h, 12, be);
  hd.dmin = field<float>(h, 76, be);
  hd.dmax = field<float>(h, 80, be);
  hd.dmean = field<float>(h, 84, be);
  hd.extendedBytes = field<std::int32_t>(h, 92, be);
  hd.rms = field<float>(h, 216, be);
  if (field<std::int32_t>(h, 152, be) == kImodStamp) hd.signedBytes = (field<std::int32_t>(h, 156, be) & 1) != 0;

  for (int a = 0; a < 3; ++a)
    if (hd.n[a] < 1)
      failInput(file, "the map size " + std::to_string(hd.n[0]) + " x " + std::to_string(hd.n[1]) + " x " +
                          std::to_string(hd.n[2]) + " has a side that is not positive (not an MRC map, or a corrupt header)");
  if (!knownMode(hd.mode)) failInput(file, "unknown MRC data mode " + std::to_string(hd.mode));
  if (hd.mode == 3 || hd.mode == 4)
    failInput(file, "MRC mode " + std::to_string(hd.mode) + " holds complex numbers (a Fourier transform), not a density map");
  if (hd.mode == 101) failInput(file, "MRC mode 101 (4-bit packed data) is not supported; convert the map to mode 0 or 2");
  if (hd.extendedBytes < 0) failInput(file, "the extended header size (NSYMBT) is negative: " + std::to_string(hd.extendedBytes));

  const auto& o = hd.axisOrder;
  if (o[0] == 0 && o[1] == 0 && o[2] == 0) {
    hd.axisOrder = {1, 2, 3};
    warnings.push_back("the header gives no axis order (MAPC/MAPR/MAPS); columns, rows and sections are taken as X, Y, Z");
  } else if (!(o[0] >= 1 && o[0] <= 3 && o[1] >= 1 && o[1] <= 3 && o[2] >= 1 && o[2] <= 3 && o[0] != o[1] &&
               o[0] != o[2] && o[1] != o[2])) {
    failInput(file, "the axis order MAPC/MAPR/MAPS = " + std::to_string(o[0]) + "/" + std::to_string(o[1]) + "/" +
                        std::to_string(o[2]) + " is not a permutation of 1, 2, 3");
  }
  return hd;
}

SampleType sampleTypeOf(const Header& h) {
  switch (h.mode) {
    case 0: return h.signedBytes ? SampleType::Int8 : SampleType::UInt8;
    case 1: return SampleType::Int16;
    case 2: return SampleType::Float32;
    case 6: return SampleType::UInt16;
    default: return SampleType::Float16;  // 12
  }
}

// Unit vectors of the crystal axes a, b, c in Cartesian space (a along X, b in the XY plane).
std::array<Vec3, 3> crystalAxes(const Header& h, const std::string& file, std::vector<std::string>& warnings) {
  std::array<double, 3> deg{h.angles[0], h.angles[1], h.angles[2]};
  bool valid = true;
  for (double d : deg) valid = valid && std::isfinite(d) && d > 0 && d < 180;
  if (!valid) {
    if (!(deg[0] == 0 && deg[1] == 0 && deg[2] == 0))
      warnings.push_back("the cell angles are not valid; the axes are taken as orthogonal");
    deg = {90, 90, 90};
  }
  const double ca = std::cos(deg[0] * M_PI / 180), cb = std::cos(deg[1] * M_PI / 180);
  const double cg = std::cos(deg[2] * M_PI / 180), sg = std::sin(deg[2] * M_PI / 180);
  const double cx = cb, cy = (ca - cb * cg) / sg;
  const double cz2 = 1 - cx * cx - cy * cy;
  if (!(cz2 > 1e-9)) failInput(file, "the cell angles do not describe a cell (alpha, beta, gamma cannot close)");
  auto clean = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; };
  return {Vec3(1, 0, 0), Vec3(clean(cg), clean(sg), 0), Vec3(clean(cx), clean(cy), std::sqrt(cz2))};
}

void setGeometry(ImageVolume& im, const Header& h, const std::string& file, std::vector<std::string>& warnings) {
  const std::array<Vec3, 3> axes = crystalAxes(h, file, warnings);
  bool guessedSize = false;
  Vec3 start = Vec3::Zero();
  for (int a = 0; a < 3; ++a) {
    const int axis = h.axisOrder[a] - 1;  // crystal axis of this index axis
    const double cell = h.cell[axis];
    const int m = h.sampling[axis];
    double size = 1.0;
    if (std::isfinite(cell) && cell > 0 && m > 0) size = cell / m;
    else guessedSize = true;
    im.spacing[a] = size;
    im.direction.col(a) = axes[axis];
    start[a] = h.start[a];
  }
  if (guessedSize) warnings.push_back("the header gives no cell size or sampling; voxels are taken as 1 Å");
  const Vec3 headerOrigin(h.origin[0], h.origin[1], h.origin[2]);
  if (headerOrigin.allFinite() && headerOrigin != Vec3::Zero()) im.origin = headerOrigin;
  else im.origin = im.direction * start.cwiseProduct(im.spacing);
  im.unit = "Å";
}

void setStatistics(ImageVolume& im, const Header& h, std::vector<std::string>& warnings) {
  double mean = h.dmean, rms = h.rms;
  const bool headerValid = std::isfinite(h.dmean) && std::isfinite(h.rms) && h.rms > 0 && h.dmax >= h.dmin;
  if (!headerValid) {
    double sum = 0, sum2 = 0;
    for (float v : im.voxels) {
      sum += v;
      sum2 += double(v) * v;
    }
    const double n = double(im.voxels.size());
    mean = sum / n;
    rms = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    warnings.push_back("the header has no valid mean and RMS; they were computed from the data");
  }
  // The contour that Coot and other map viewers start from: 1.5 RMS above the mean.
  if (rms > 0) im.recommendedLevel = mean + 1.5 * rms;
}

}  // namespace

ImageRead readMrc(const std::filesystem::path& path) {
  const std::string file = displayName(path);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) failInput(file, "is a folder, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) failInput(file, "no such file");
  if (size < kHeaderSize)
    failInput(file, "is too short for an MRC/CCP4 map: " + std::to_string(size) + " bytes, and the header alone takes 1024");
  std::ifstream in(path, std::ios::binary);
  if (!in) failInput(file, std::string("cannot be opened: ") + std::strerror(errno));
  char header[kHeaderSize];
  in.read(header, kHeaderSize);
  if (!in) failInput(file, "the header could not be read");

  ImageRead out;
  const Header h = parseHeader(header, file, out.warnings);
  const SampleType type = sampleTypeOf(h);
  const std::size_t count = checkedVoxelCount({h.n[0], h.n[1], h.n[2]}, file);
  const std::uint64_t dataStart = kHeaderSize + std::uint64_t(h.extendedBytes);
  const std::uint64_t dataBytes = std::uint64_t(count) * sampleSize(type);
  if (dataStart > size)
    failInput(file, "the extended header (NSYMBT = " + std::to_string(h.extendedBytes) + " bytes) runs past the end of the file");
  if (size - dataStart < dataBytes)
    failInput(file, "is truncated: " + std::to_string(h.n[0]) + " x " + std::to_string(h.n[1]) + " x " + std::to_string(h.n[2]) +
                        " " + sampleName(type) + " voxels need " + std::to_string(dataBytes) + " bytes after the " +
                        std::to_string(dataStart) + "-byte header, but the file has " + std::to_string(size - dataStart));
  if (size - dataStart > dataBytes)
    out.warnings.push_back(std::to_string(size - dataStart - dataBytes) + " bytes after the voxel data were ignored");

  ImageVolume& im = out.image;
  im.dims = {h.n[0], h.n[1], h.n[2]};
  setGeometry(im, h, file, out.warnings);
  detail::reserveHuge(im.voxels, count);  // a big map's pages come 2 MB at a time
  im.voxels.resize(count);
  in.seekg(std::streamoff(dataStart));
  const bool swap = h.bigEndian != (std::endian::native == std::endian::big);
  if (type == SampleType::Float32 && !swap) {
    // The file holds the voxels as they are kept: read straight into them.
    in.read(reinterpret_cast<char*>(im.voxels.data()), std::streamsize(count * sizeof(float)));
    if (!in) failInput(file, "the voxel data could not be read");
  } else {
    const std::size_t chunkVoxels = std::min(count, (std::size_t(1) << 24) / sampleSize(type));
    std::vector<char> chunk(chunkVoxels * sampleSize(type));
    for (std::size_t done = 0; done < count;) {
      const std::size_t n = std::min(chunkVoxels, count - done);
      in.read(chunk.data(), std::streamsize(n * sampleSize(type)));
      if (!in) failInput(file, "the voxel data could not be read");
      convertSamples(chunk.data(), n, type, swap, im.voxels.data() + done);
      done += n;
    }
  }
  setStatistics(im, h, out.warnings);
  detectLabels(im, type);
  return out;
}

namespace {

// The crystal axis (0 = X) of each index axis and the cell angles, when the direction matrix is
// what an MRC header can say: columns are crystal axes in the frame with a along X and b in XY.
bool mrcAxes(const Eigen::Matrix3d& direction, std::array<int, 3>& axisOf, std::array<double, 3>& angles) {
  for (int perm = 0; perm < 6; ++perm) {
    static const int kPerms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    std::array<Vec3, 3> basis;  // a, b, c
    for (int i = 0; i < 3; ++i) basis[kPerms[perm][i]] = direction.col(i);
    const Vec3 &a = basis[0], &b = basis[1], &c = basis[2];
    if ((a - Vec3(1, 0, 0)).norm() > 1e-6 || std::abs(b.z()) > 1e-6 || b.y() <= 0 || c.z() <= 0) continue;
    angles = {std::acos(std::clamp(b.dot(c), -1.0, 1.0)) * 180 / M_PI, std::acos(std::clamp(a.dot(c), -1.0, 1.0)) * 180 / M_PI,
              std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI};
    for (int i = 0; i < 3; ++i) axisOf[i] = kPerms[perm][i];
    return true;
  }
  return false;
}

template <class T>
void put(char* header, std::size_t offset, T v) {
  std::memcpy(header + offset, &v, sizeof(T));
}

}  // namespace

void writeMrc(const std::filesystem::path& path, const ImageVolume& image) {
  const std::string file = displayName(path);
  if (image.voxels.size() != image.voxelCount() || image.voxels.empty()) failInput(file, "the image has no voxels to write");
  std::array<int, 3> axisOf{};
  std::array<double, 3> angles{};
  if (!mrcAxes(image.direction, axisOf, angles))
    failInput(file, "an MRC map cannot hold this orientation (rotated or mirrored axes); save it as .nii or .mha");
  static_assert(std::endian::native == std::endian::little, "the MRC writer writes the machine's byte order as little endian");

  char h[kHeaderSize] = {};
  std::array<int, 3> sampling{};
  std::array<float, 3> cell{};
  for (int i = 0; i < 3; ++i) {
    sampling[axisOf[i]] = image.dims[i];
    cell[axisOf[i]] = float(image.dims[i] * image.spacing[i]);
  }
  double sum = 0, sum2 = 0;
  float lo = image.voxels[0], hi = image.voxels[0];
  for (float v : image.voxels) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    sum2 += double(v) * v;
  }
  const double n = double(image.voxels.size());
  const double mean = sum / n;
  for (int i = 0; i < 3; ++i) {
    put<std::int32_t>(h, 4 * i, image.dims[i]);
    put<std::int32_t>(h, 28 + 4 * i, sampling[i]);
    put<float>(h, 40 + 4 * i, cell[i]);
    put<float>(h, 52 + 4 * i, float(angles[i]));
    put<std::int32_t>(h, 64 + 4 * i, axisOf[i] + 1);
    put<float>(h, 196 + 4 * i, float(image.origin[i]));
  }
  put<std::int32_t>(h, 12, 2);  // float32
  put<float>(h, 76, lo);
  put<float>(h, 80, hi);
  put<float>(h, 84, float(mean));
  put<std::int32_t>(h, 88, 1);  // space group P1: a single volume
  put<std::int32_t>(h, 108, 20140);  // MRC2014
  std::memcpy(h + 208, "MAP ", 4);
  h[212] = 0x44;
  h[213] = 0x44;
  put<float>(h, 216, float(std::sqrt(std::max(0.0, sum2 / n - mean * mean))));
  put<std::int32_t>(h, 220, 1);
  const char label[] = "written by bimesh";
  std::memcpy(h + 224, label, sizeof label - 1);

  writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(h, kHeaderSize);
    out.write(reinterpret_cast<const char*>(image.voxels.data()), std::streamsize(image.voxels.size() * sizeof(float)));
    if (!out) throw Error(Error::Kind::Failure, "cannot write " + file);
  });
}

}  // namespace bimesh::io
