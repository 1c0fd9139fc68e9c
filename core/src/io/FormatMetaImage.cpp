// MetaImage (.mha, .mhd), read and written here: VTK's reader drops the TransformMatrix, and the
// format is a short text header. Data inline (LOCAL) or in a detached file (HeaderSize bytes
// skipped, -1: the data is at the end), raw or zlib-compressed. World = Offset + TransformMatrix
// * (index * ElementSpacing), the TransformMatrix listing each axis's direction in turn (ITK).

#include "io/ImageFormats.h"

#include "util/Text.h"

#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <map>

namespace bimesh::io {
namespace {

struct MetaHeader {
  std::map<std::string, std::string> fields;  // keys in lower case
  std::size_t dataOffset = 0;                 // where LOCAL data starts in the header file
};

MetaHeader parseHeader(std::string_view bytes, const std::string& file) {
  MetaHeader h;
  std::size_t pos = 0;
  int line = 0;
  while (pos < bytes.size()) {
    ++line;
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view text = util::trim(bytes.substr(pos, end - pos));
    pos = std::min(bytes.size(), end + 1);
    if (text.empty()) continue;
    const auto eq = text.find('=');
    if (eq == std::string_view::npos)
      failInput(file, "line " + std::to_string(line) + ": not a MetaImage header line ('Key = Value' expected)");
    const std::string key = util::lower(util::trim(text.substr(0, eq)));
    h.fields[key] = std::string(util::trim(text.substr(eq + 1)));
    if (key == "elementdatafile") {
      h.dataOffset = pos;
      return h;
    }
    if (line > 200) break;
  }
  failInput(file, "not a MetaImage file: no ElementDataFile line in the header");
}

std::vector<double> numbers(const MetaHeader& h, const std::string& key, std::size_t n, const std::string& file) {
  const auto it = h.fields.find(key);
  if (it == h.fields.end()) return {};
  std::vector<double> out;
  for (std::string_view t : util::splitWhitespace(it->second)) {
    double v;
    if (!util::parseDouble(t, v) || !std::isfinite(v)) failInput(file, key + " holds '" + std::string(t.substr(0, 30)) + "', not a number");
    out.push_back(v);
  }
  if (out.size() < n) failInput(file, key + " needs " + std::to_string(n) + " numbers, it has " + std::to_string(out.size()));
  return out;
}

bool boolField(const MetaHeader& h, const std::string& key) {
  const auto it = h.fields.find(key);
  return it != h.fields.end() && (util::iequals(it->second, "true") || it->second == "1");
}

SampleType elementType(const std::string& name, const std::string& file) {
  static const std::pair<const char*, SampleType> kTypes[] = {
      {"MET_CHAR", SampleType::Int8},       {"MET_UCHAR", SampleType::UInt8},      {"MET_SHORT", SampleType::Int16},
      {"MET_USHORT", SampleType::UInt16},   {"MET_INT", SampleType::Int32},        {"MET_UINT", SampleType::UInt32},
      {"MET_LONG", SampleType::Int32},      {"MET_ULONG", SampleType::UInt32},     {"MET_LONG_LONG", SampleType::Int64},
      {"MET_ULONG_LONG", SampleType::UInt64}, {"MET_FLOAT", SampleType::Float32}, {"MET_DOUBLE", SampleType::Float64}};
  for (const auto& [n, t] : kTypes)
    if (util::iequals(name, n)) return t;
  failInput(file, "unknown or unsupported ElementType '" + name.substr(0, 40) + "'");
}

std::string inflateExactly(std::string_view compressed, std::size_t expected, const std::string& file) {
  if (compressed.size() > UINT32_MAX) failInput(file, "compressed voxel data over 4 GB is not supported");
  std::string out(expected, '\0');
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) failInput(file, "cannot start zlib decompression");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  zs.avail_in = uInt(compressed.size());
  std::size_t produced = 0;
  while (produced < expected) {
    zs.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
    zs.avail_out = uInt(std::min<std::size_t>(expected - produced, std::size_t(1) << 30));
    const int rc = inflate(&zs, Z_NO_FLUSH);
    produced = zs.total_out;
    if (rc != Z_OK) break;  // the end of the stream, corrupt data, or no input left
  }
  inflateEnd(&zs);
  if (produced < expected)
    failInput(file, "the compressed voxel data is truncated or corrupt: it gives " + std::to_string(produced) +
                        " bytes of the " + std::to_string(expected) + " the header's size needs");
  return out;
}

}  // namespace

ImageRead readMetaImage(const std::filesystem::path& path) {
  const std::string file = displayName(path);
  const std::string bytes = readWholeFile(path);
  const MetaHeader h = parseHeader(bytes, file);
  ImageRead out;

  if (auto it = h.fields.find("objecttype"); it != h.fields.end() && !util::iequals(it->second, "Image"))
    failInput(file, "the MetaImage object type is '" + it->second.substr(0, 30) + "', not Image");
  const std::vector<double> ndims = numbers(h, "ndims", 1, file);
  if (ndims.empty()) failInput(file, "the header has no NDims");
  const int nd = int(ndims[0]);
  if (nd < 2 || nd > 4 || nd != ndims[0]) failInput(file, "NDims = " + util::formatDouble(ndims[0]) + ": only 2D and 3D images are read");
  const std::vector<double> size = numbers(h, "dimsize", std::size_t(nd), file);
  if (size.empty()) failInput(file, "the header has no DimSize");
  if (nd == 4 && size[3] != 1) out.warnings.push_back("the image has " + util::formatDouble(size[3]) + " time points; only the first was read");
  std::array<std::int64_t, 3> dims{1, 1, 1};
  for (int a = 0; a < std::min(nd, 3); ++a) {
    if (size[a] != std::floor(size[a]) || size[a] > 1e9) failInput(file, "DimSize holds " + util::formatDouble(size[a]) + ", not a size");
    dims[a] = std::int64_t(size[a]);
  }
  const std::size_t count = checkedVoxelCount(dims, file);
  if (auto it = h.fields.find("elementnumberofchannels"); it != h.fields.end() && it->second != "1")
    failInput(file, "the image has " + it->second + " channels per voxel; bimesh needs one (grey levels or labels)");
  const auto typeIt = h.fields.find("elementtype");
  if (typeIt == h.fields.end()) failInput(file, "the header has no ElementType");
  const SampleType type = elementType(typeIt->second, file);
  const bool msb = boolField(h, "elementbyteordermsb") || boolField(h, "binarydatabyteordermsb");
  const bool compressed = boolField(h, "compresseddata");
  const std::size_t dataBytes = count * sampleSize(type);

  // Geometry.
  Vec3 spacing = Vec3::Ones();
  std::vector<double> s = numbers(h, "elementspacing", std::size_t(std::min(nd, 3)), file);
  if (s.empty()) s = numbers(h, "elementsize", std::size_t(std::min(nd, 3)), file);
  for (int a = 0; a < std::min<int>(nd, 3) && a < int(s.size()); ++a) spacing[a] = std::abs(s[a]);
  Vec3 origin = Vec3::Zero();
  for (const char* key : {"offset", "position", "origin"}) {
    const std::vector<double> o = numbers(h, key, std::size_t(std::min(nd, 3)), file);
    if (o.empty()) continue;
    for (int a = 0; a < std::min(nd, 3); ++a) origin[a] = o[a];
    break;
  }
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();
  for (const char* key : {"transformmatrix", "rotation", "orientation"}) {
    const std::vector<double> m = numbers(h, key, std::size_t(nd * nd), file);
    if (m.empty()) continue;
    for (int axis = 0; axis < std::min(nd, 3); ++axis)
      for (int r = 0; r < std::min(nd, 3); ++r) direction(r, axis) = m[std::size_t(axis * nd + r)];
    break;
  }
  ImageVolume& im = out.image;
  im.dims = {int(dims[0]), int(dims[1]), int(dims[2])};
  setAffine(im, direction * spacing.asDiagonal(), origin, file);
  im.unit = "mm";

  // Where the voxels are.
  const std::string dataName = h.fields.at("elementdatafile");
  std::string detached;
  std::string_view source;
  std::string sourceName = "the voxel data";
  if (util::iequals(dataName, "LOCAL")) {
    source = std::string_view(bytes).substr(h.dataOffset);
  } else if (util::iequals(dataName, "LIST") || dataName.find('%') != std::string::npos) {
    failInput(file, "voxel data split over several files (ElementDataFile = " + dataName.substr(0, 40) + ") is not supported");
  } else {
    const std::filesystem::path dataPath = path.parent_path() / dataName;
    sourceName = "the data file " + dataName;
    std::error_code ec;
    if (!std::filesystem::exists(dataPath, ec)) failInput(file, "its data file " + dataName + " does not exist");
    detached = readWholeFile(dataPath);
    source = detached;
  }
  double headerSize = 0;
  if (auto it = h.fields.find("headersize"); it != h.fields.end() && !util::parseDouble(it->second, headerSize))
    failInput(file, "HeaderSize holds '" + it->second.substr(0, 30) + "', not a number");
  if (headerSize == -1) {
    if (compressed) failInput(file, "HeaderSize = -1 (data at the end) cannot be used with compressed data");
    if (source.size() < dataBytes)
      failInput(file, sourceName + " holds " + std::to_string(source.size()) + " bytes, the header's voxels need " + std::to_string(dataBytes));
    source = source.substr(source.size() - dataBytes);
  } else if (headerSize < 0 || headerSize != std::floor(headerSize)) {
    failInput(file, "HeaderSize = " + util::formatDouble(headerSize) + " is not a byte count");
  } else if (headerSize > double(source.size())) {
    failInput(file, sourceName + " is shorter (" + std::to_string(source.size()) + " bytes) than the HeaderSize of " +
                        util::formatDouble(headerSize) + " bytes to skip");
  } else {
    source = source.substr(std::size_t(headerSize));
  }

  std::string inflated;
  if (compressed) {
    if (auto it = h.fields.find("compresseddatasize"); it != h.fields.end()) {
      double n = 0;
      if (!util::parseDouble(it->second, n) || n < 0) failInput(file, "CompressedDataSize is not a byte count");
      if (n > double(source.size()))
        failInput(file, sourceName + " is truncated: CompressedDataSize is " + it->second + " bytes, only " +
                            std::to_string(source.size()) + " follow the header");
      source = source.substr(0, std::size_t(n));
    }
    inflated = inflateExactly(source, dataBytes, file);
    source = inflated;
  } else if (source.size() < dataBytes) {
    failInput(file, sourceName + " is truncated: the header's " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                        " x " + std::to_string(dims[2]) + " " + sampleName(type) + " voxels need " + std::to_string(dataBytes) +
                        " bytes, there are " + std::to_string(source.size()));
  } else if (source.size() > dataBytes) {
    out.warnings.push_back(std::to_string(source.size() - dataBytes) + " bytes after the voxel data were ignored");
  }
  im.voxels.resize(count);
  convertSamples(source.data(), count, type, msb != (std::endian::native == std::endian::big), im.voxels.data());
  detectLabels(im, type);
  return out;
}

void writeMetaImage(const std::filesystem::path& path, const ImageVolume& image) {
  const std::string file = displayName(path);
  if (image.voxels.empty() || image.voxels.size() != image.voxelCount()) failInput(file, "the image has no voxels to write");
  static_assert(std::endian::native == std::endian::little, "the MetaImage writer writes the machine's byte order");
  // Label images keep integer voxels, so they read back as labels.
  std::string data;
  const char* type = "MET_FLOAT";
  const std::size_t n = image.voxels.size();
  if (image.isLabelImage && fitsInteger(image, 0, 255)) {
    type = "MET_UCHAR";
    data.resize(n);
    for (std::size_t i = 0; i < n; ++i) data[i] = char(static_cast<unsigned char>(image.voxels[i]));
  } else if (image.isLabelImage && fitsInteger(image, -32768, 32767)) {
    type = "MET_SHORT";
    data.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto v = static_cast<std::int16_t>(image.voxels[i]);
      std::memcpy(data.data() + 2 * i, &v, 2);
    }
  }
  const bool detached = util::lower(path.extension().string()) == ".mhd";
  auto rawPath = path;
  rawPath.replace_extension(".raw");
  std::string header = "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\n";
  auto list = [&](const char* key, auto values) {
    header += key;
    header += " =";
    for (double v : values) header += " " + util::formatDouble(v);
    header += "\n";
  };
  std::vector<double> m;
  for (int axis = 0; axis < 3; ++axis)
    for (int r = 0; r < 3; ++r) m.push_back(image.direction(r, axis));
  list("TransformMatrix", m);
  list("Offset", std::vector<double>{image.origin.x(), image.origin.y(), image.origin.z()});
  list("ElementSpacing", std::vector<double>{image.spacing.x(), image.spacing.y(), image.spacing.z()});
  list("DimSize", std::vector<double>{double(image.dims[0]), double(image.dims[1]), double(image.dims[2])});
  header += std::string("ElementType = ") + type + "\n";
  header += "ElementDataFile = " + (detached ? rawPath.filename().string() : std::string("LOCAL")) + "\n";
  const std::string_view voxels = data.empty() ? std::string_view(reinterpret_cast<const char*>(image.voxels.data()), n * sizeof(float))
                                               : std::string_view(data);
  if (detached) {
    writeFileAtomically(rawPath, voxels);
    writeFileAtomically(path, header);
  } else {
    std::string all = std::move(header);
    all.append(voxels);
    writeFileAtomically(path, all);
  }
}

}  // namespace bimesh::io
