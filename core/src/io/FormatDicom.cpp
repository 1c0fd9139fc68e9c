// DICOM images, read here: VTK's reader cannot read enhanced multi-frame files and loses the
// patient orientation. Reads classic slice series (a folder) and single files, including
// enhanced multi-frame images (per-frame and shared functional groups), with uncompressed
// transfer syntaxes (implicit and explicit VR little endian, explicit big endian, deflated).
// World coordinates are DICOM's patient coordinates (LPS, mm): ImagePositionPatient of the first
// slice, ImageOrientationPatient for rows and columns, slices sorted along their normal.

#include "io/ImageFormats.h"

#include "util/Text.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

namespace bimesh::io {
namespace {

constexpr std::uint32_t tag(std::uint16_t group, std::uint16_t element) { return (std::uint32_t(group) << 16) | element; }

constexpr std::uint32_t kTransferSyntax = tag(0x0002, 0x0010);
constexpr std::uint32_t kSeriesUid = tag(0x0020, 0x000E);
constexpr std::uint32_t kInstanceNumber = tag(0x0020, 0x0013);
constexpr std::uint32_t kPosition = tag(0x0020, 0x0032);
constexpr std::uint32_t kOrientation = tag(0x0020, 0x0037);
constexpr std::uint32_t kSamplesPerPixel = tag(0x0028, 0x0002);
constexpr std::uint32_t kFrames = tag(0x0028, 0x0008);
constexpr std::uint32_t kRows = tag(0x0028, 0x0010);
constexpr std::uint32_t kColumns = tag(0x0028, 0x0011);
constexpr std::uint32_t kPixelSpacing = tag(0x0028, 0x0030);
constexpr std::uint32_t kBitsAllocated = tag(0x0028, 0x0100);
constexpr std::uint32_t kBitsStored = tag(0x0028, 0x0101);
constexpr std::uint32_t kPixelRepresentation = tag(0x0028, 0x0103);
constexpr std::uint32_t kRescaleIntercept = tag(0x0028, 0x1052);
constexpr std::uint32_t kRescaleSlope = tag(0x0028, 0x1053);
constexpr std::uint32_t kSliceThickness = tag(0x0018, 0x0050);
constexpr std::uint32_t kSliceSpacing = tag(0x0018, 0x0088);
constexpr std::uint32_t kSharedGroups = tag(0x5200, 0x9229);
constexpr std::uint32_t kPerFrameGroups = tag(0x5200, 0x9230);
constexpr std::uint32_t kPlanePositionSeq = tag(0x0020, 0x9113);
constexpr std::uint32_t kPlaneOrientationSeq = tag(0x0020, 0x9116);
constexpr std::uint32_t kPixelMeasuresSeq = tag(0x0028, 0x9110);
constexpr std::uint32_t kValueTransformSeq = tag(0x0028, 0x9145);
constexpr std::uint32_t kPixelData = tag(0x7FE0, 0x0010);
constexpr std::uint32_t kItem = tag(0xFFFE, 0xE000);
constexpr std::uint32_t kItemEnd = tag(0xFFFE, 0xE00D);
constexpr std::uint32_t kSequenceEnd = tag(0xFFFE, 0xE0DD);
constexpr std::uint32_t kUndefined = 0xFFFFFFFFu;

// Sequences we read inside; implicit VR files do not say which elements are sequences.
bool knownSequence(std::uint32_t t) {
  return t == kSharedGroups || t == kPerFrameGroups || t == kPlanePositionSeq || t == kPlaneOrientationSeq ||
         t == kPixelMeasuresSeq || t == kValueTransformSeq;
}

struct Dataset;
struct Element {
  std::uint32_t tag = 0;
  std::string_view value;
  std::vector<Dataset> items;  // for sequences
  bool encapsulated = false;   // pixel data of undefined length: compressed fragments
};
struct Dataset {
  std::vector<Element> elements;
  const Element* find(std::uint32_t t) const {
    for (const Element& e : elements)
      if (e.tag == t) return &e;
    return nullptr;
  }
};

class Parser {
public:
  Parser(std::string_view data, std::string file, bool explicitVr, bool bigEndian)
      : data_(data), file_(std::move(file)), explicit_(explicitVr), big_(bigEndian) {}

  Dataset parse(std::size_t start) {
    pos_ = start;
    return dataset(data_.size(), false, 0);
  }
  bool bigEndian() const { return big_; }

private:
  [[noreturn]] void fail(const std::string& message) const {
    failInput(file_, "at byte " + std::to_string(pos_) + ": " + message);
  }
  void need(std::size_t n) const {
    if (n > data_.size() - pos_) fail("the file ends inside a data element (truncated?)");
  }
  std::uint16_t u16() {
    need(2);
    const auto* p = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
    pos_ += 2;
    return big_ ? std::uint16_t((p[0] << 8) | p[1]) : std::uint16_t(p[0] | (p[1] << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t a = u16(), b = u16();
    return big_ ? (a << 16) | b : a | (b << 16);
  }

  Dataset dataset(std::size_t end, bool untilItemEnd, int depth) {
    if (depth > 12) fail("sequences are nested too deeply");
    Dataset ds;
    while (pos_ < end) {
      const std::size_t at = pos_;
      const std::uint32_t t = (std::uint32_t(u16()) << 16) | u16();
      if (t == kItemEnd || t == kSequenceEnd) {
        u32();
        if (untilItemEnd) return ds;
        fail("an item or sequence ends where none began");
      }
      Element e;
      e.tag = t;
      bool sequence = false;
      bool implicitInside = false;
      std::uint32_t length;
      if (explicit_ && t != kItem) {
        need(2);
        const std::string_view vr = data_.substr(pos_, 2);
        pos_ += 2;
        static const char* kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
        const bool longForm = std::any_of(std::begin(kLong), std::end(kLong), [&](const char* v) { return vr == v; });
        if (longForm) {
          u16();
          length = u32();
        } else {
          length = u16();
        }
        sequence = vr == "SQ";
        implicitInside = vr == "UN" && length == kUndefined;
      } else {
        length = u32();
        sequence = knownSequence(t) || (length == kUndefined && t != kPixelData);
      }
      if (t == kPixelData && length == kUndefined) {
        e.encapsulated = true;
        ds.elements.push_back(std::move(e));
        return ds;  // nothing after the pixel data matters
      }
      if (sequence || implicitInside) {
        const bool wasExplicit = explicit_;
        if (implicitInside) explicit_ = false;
        e.items = sequenceItems(length, depth);
        explicit_ = wasExplicit;
      } else {
        if (length == kUndefined) fail("element (" + hex(t) + ") has an undefined length");
        need(length);
        e.value = data_.substr(pos_, length);
        pos_ += length;
      }
      if (pos_ <= at) fail("the parser made no progress");
      ds.elements.push_back(std::move(e));
    }
    if (untilItemEnd && end == data_.size()) fail("the file ends inside a sequence item");
    return ds;
  }

  std::vector<Dataset> sequenceItems(std::uint32_t length, int depth) {
    std::vector<Dataset> items;
    const std::size_t end = length == kUndefined ? data_.size() : checkedEnd(length);
    while (pos_ < end) {
      const std::uint32_t t = (std::uint32_t(u16()) << 16) | u16();
      const std::uint32_t itemLength = u32();
      if (t == kSequenceEnd) break;
      if (t != kItem) fail("a sequence holds element (" + hex(t) + ") where an item was expected");
      if (itemLength == kUndefined) items.push_back(dataset(data_.size(), true, depth + 1));
      else items.push_back(dataset(checkedEnd(itemLength), false, depth + 1));
    }
    return items;
  }

  std::size_t checkedEnd(std::uint32_t length) {
    need(length);
    return pos_ + length;
  }

  static std::string hex(std::uint32_t t) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04X,%04X", t >> 16, t & 0xffff);
    return buf;
  }

  std::string_view data_;
  std::string file_;
  bool explicit_, big_;
  std::size_t pos_ = 0;
};

std::string_view text(const Element* e) {
  if (!e) return {};
  std::string_view v = e->value;
  while (!v.empty() && (v.back() == '\0' || v.back() == ' ')) v.remove_suffix(1);
  return util::trim(v);
}

std::vector<double> numbers(const Element* e) {
  std::vector<double> out;
  std::string_view v = text(e);
  while (!v.empty()) {
    const auto bs = v.find('\\');
    double d;
    if (util::parseDouble(util::trim(v.substr(0, bs)), d)) out.push_back(d);
    if (bs == std::string_view::npos) break;
    v = v.substr(bs + 1);
  }
  return out;
}

// A file parsed: the dataset and the bytes it points into.
struct DicomFile {
  std::string bytes;
  std::string inflated;  // the dataset of a deflated transfer syntax
  Dataset data;
  bool bigEndian = false;
  std::string name;
};

bool hasPreamble(std::string_view b) { return b.size() >= 132 && b.substr(128, 4) == "DICM"; }

std::unique_ptr<DicomFile> parseFile(const std::filesystem::path& path) {
  auto f = std::make_unique<DicomFile>();
  f->name = displayName(path);
  f->bytes = readWholeFile(path);
  std::string_view b = f->bytes;
  std::size_t start = 0;
  std::string syntax = "1.2.840.10008.1.2";  // files without a meta header: implicit VR little endian
  auto le16 = [&](std::size_t at) {
    return std::uint16_t(static_cast<unsigned char>(b[at]) | (static_cast<unsigned char>(b[at + 1]) << 8));
  };
  const bool preamble = hasPreamble(b);
  if (!preamble && (b.size() < 8 || (le16(0) != 0x0008 && le16(0) != 0x0002)))
    failInput(f->name, "not a DICOM file (no DICM signature at byte 128)");
  std::size_t pos = preamble ? 132 : 0;
  // The meta group (0002) is always explicit VR little endian; it names the transfer syntax.
  while (pos + 8 <= b.size() && le16(pos) == 0x0002) {
    const std::string_view vr = b.substr(pos + 4, 2);
    std::uint32_t length;
    std::size_t header;
    if (vr == "OB" || vr == "OW" || vr == "UN" || vr == "UT" || vr == "SQ") {
      if (pos + 12 > b.size()) failInput(f->name, "the DICOM meta header is truncated");
      length = std::uint32_t(le16(pos + 8)) | (std::uint32_t(le16(pos + 10)) << 16);
      header = 12;
    } else {
      length = le16(pos + 6);
      header = 8;
    }
    if (length > b.size() - pos - header) failInput(f->name, "the DICOM meta header is truncated");
    if (tag(0x0002, le16(pos + 2)) == kTransferSyntax) {
      Element e;
      e.value = b.substr(pos + header, length);
      syntax = std::string(text(&e));
    }
    pos += header + length;
  }
  start = pos;
  bool explicitVr = true, big = false;
  if (syntax == "1.2.840.10008.1.2") {
    explicitVr = false;
  } else if (syntax == "1.2.840.10008.1.2.1") {
  } else if (syntax == "1.2.840.10008.1.2.2") {
    big = true;
  } else if (syntax == "1.2.840.10008.1.2.1.99") {
    // Deflated explicit VR little endian: the dataset after the meta group is raw deflate.
    z_stream zs{};
    if (inflateInit2(&zs, -15) != Z_OK) failInput(f->name, "cannot start deflate decompression");
    std::string out(std::max<std::size_t>(4 * (b.size() - start), 1 << 16), '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(b.data() + start));
    zs.avail_in = uInt(b.size() - start);
    int rc = Z_OK;
    while (rc == Z_OK) {
      if (zs.total_out == out.size()) out.resize(out.size() * 2);
      zs.next_out = reinterpret_cast<Bytef*>(out.data() + zs.total_out);
      zs.avail_out = uInt(out.size() - zs.total_out);
      rc = inflate(&zs, Z_NO_FLUSH);
    }
    out.resize(zs.total_out);
    inflateEnd(&zs);
    if (rc != Z_STREAM_END) failInput(f->name, "the deflated DICOM data is truncated or corrupt");
    f->inflated = std::move(out);
    b = f->inflated;
    start = 0;
  } else {
    failInput(f->name, "compressed DICOM pixel data (transfer syntax " + syntax.substr(0, 64) +
                           ": JPEG, JPEG 2000, RLE...) is not supported; decompress it first (gdcmconv --raw, dcmdjpeg)");
  }
  Parser parser(b, f->name, explicitVr, big);
  f->data = parser.parse(start);
  f->bigEndian = big;
  return f;
}

// One image plane with its geometry and its pixels in the file.
struct Slice {
  Vec3 position = Vec3::Zero();
  Vec3 rowDirection = Vec3::UnitX(), columnDirection = Vec3::UnitY();
  double rowSpacing = 1, columnSpacing = 1;  // between rows, between columns
  bool hasPosition = false;
  double slope = 1, intercept = 0;
  double instance = 0;
  const char* pixels = nullptr;
  const DicomFile* file = nullptr;
};

struct PixelFormat {
  int rows = 0, columns = 0, bitsAllocated = 0, bitsStored = 0;
  bool isSigned = false;
  bool operator==(const PixelFormat&) const = default;
};

// The element `t` in a functional group of a frame: per-frame first, then shared.
const Element* inGroups(const Dataset* perFrame, const Dataset* shared, std::uint32_t sequence, std::uint32_t t) {
  for (const Dataset* groups : {perFrame, shared}) {
    if (!groups) continue;
    const Element* seq = groups->find(sequence);
    if (seq && !seq->items.empty())
      if (const Element* e = seq->items[0].find(t)) return e;
  }
  return nullptr;
}

std::uint16_t us(const Element* e, bool big) {
  if (!e || e->value.size() < 2) return 0;
  const auto* p = reinterpret_cast<const unsigned char*>(e->value.data());
  return big ? std::uint16_t((p[0] << 8) | p[1]) : std::uint16_t(p[0] | (p[1] << 8));
}

void setGeometry(Slice& s, const Element* position, const Element* orientation, const Element* spacing) {
  const std::vector<double> p = numbers(position), o = numbers(orientation), d = numbers(spacing);
  if (p.size() >= 3) {
    s.position = Vec3(p[0], p[1], p[2]);
    s.hasPosition = s.position.allFinite();
  }
  if (o.size() >= 6) {
    const Vec3 r(o[0], o[1], o[2]), c(o[3], o[4], o[5]);
    if (r.norm() > 0.5 && c.norm() > 0.5 && r.allFinite() && c.allFinite()) {
      s.rowDirection = r.normalized();
      s.columnDirection = c.normalized();
    }
  }
  if (d.size() >= 2 && d[0] > 0 && d[1] > 0) {
    s.rowSpacing = d[0];
    s.columnSpacing = d[1];
  }
}

// The slices of a file (one, or one per frame) and their pixel format.
std::vector<Slice> slicesOf(const DicomFile& f, PixelFormat& format, std::string& series, double& sliceGap) {
  const Dataset& d = f.data;
  const bool big = f.bigEndian;
  if (!d.find(kPixelData)) failInput(f.name, "holds no image (no pixel data)");
  if (d.find(kPixelData)->encapsulated) failInput(f.name, "holds compressed (encapsulated) pixel data, which is not supported");
  const int samples = d.find(kSamplesPerPixel) ? us(d.find(kSamplesPerPixel), big) : 1;
  if (samples != 1) failInput(f.name, "is a colour image (" + std::to_string(samples) + " samples per pixel); bimesh needs grey levels");
  format.rows = us(d.find(kRows), big);
  format.columns = us(d.find(kColumns), big);
  format.bitsAllocated = us(d.find(kBitsAllocated), big);
  format.bitsStored = d.find(kBitsStored) ? us(d.find(kBitsStored), big) : format.bitsAllocated;
  format.isSigned = us(d.find(kPixelRepresentation), big) == 1;
  if (format.rows < 1 || format.columns < 1) failInput(f.name, "the image has no rows or columns");
  if (format.bitsAllocated != 8 && format.bitsAllocated != 16 && format.bitsAllocated != 32)
    failInput(f.name, std::to_string(format.bitsAllocated) + " bits per pixel are not supported (8, 16 or 32)");
  if (format.bitsStored < 1 || format.bitsStored > format.bitsAllocated) format.bitsStored = format.bitsAllocated;
  const std::vector<double> frameCount = numbers(d.find(kFrames));
  const std::int64_t frames = frameCount.empty() ? 1 : std::int64_t(frameCount[0]);
  if (frames < 1 || frames > 100000) failInput(f.name, "the number of frames (" + std::to_string(frames) + ") is not plausible");
  const std::size_t frameBytes = std::size_t(format.rows) * format.columns * (format.bitsAllocated / 8);
  const std::string_view pixels = d.find(kPixelData)->value;
  if (pixels.size() < frameBytes * std::size_t(frames))
    failInput(f.name, "the pixel data is truncated: " + std::to_string(frames) + " frames of " + std::to_string(format.columns) + " x " +
                          std::to_string(format.rows) + " need " + std::to_string(frameBytes * frames) + " bytes, it has " +
                          std::to_string(pixels.size()));
  series = std::string(text(d.find(kSeriesUid)));
  const std::vector<double> gap = numbers(d.find(kSliceSpacing)), thickness = numbers(d.find(kSliceThickness));
  sliceGap = !gap.empty() && gap[0] > 0 ? gap[0] : !thickness.empty() && thickness[0] > 0 ? thickness[0] : 0;

  const Element* shared = d.find(kSharedGroups);
  const Element* perFrame = d.find(kPerFrameGroups);
  const Dataset* sharedItem = shared && !shared->items.empty() ? &shared->items[0] : nullptr;
  std::vector<Slice> out(static_cast<std::size_t>(frames));
  const std::vector<double> instance = numbers(d.find(kInstanceNumber));
  for (std::int64_t i = 0; i < frames; ++i) {
    Slice& s = out[std::size_t(i)];
    s.file = &f;
    s.pixels = pixels.data() + frameBytes * std::size_t(i);
    s.instance = (instance.empty() ? 0 : instance[0]) + double(i) / double(frames);
    const Dataset* frameItem = perFrame && std::size_t(i) < perFrame->items.size() ? &perFrame->items[std::size_t(i)] : nullptr;
    if (frameItem || sharedItem) {  // enhanced: functional groups
      setGeometry(s, inGroups(frameItem, sharedItem, kPlanePositionSeq, kPosition),
                  inGroups(frameItem, sharedItem, kPlaneOrientationSeq, kOrientation),
                  inGroups(frameItem, sharedItem, kPixelMeasuresSeq, kPixelSpacing));
      const std::vector<double> g = numbers(inGroups(frameItem, sharedItem, kPixelMeasuresSeq, kSliceSpacing));
      const std::vector<double> th = numbers(inGroups(frameItem, sharedItem, kPixelMeasuresSeq, kSliceThickness));
      if (sliceGap == 0) sliceGap = !g.empty() && g[0] > 0 ? g[0] : !th.empty() && th[0] > 0 ? th[0] : 0;
      const std::vector<double> a = numbers(inGroups(frameItem, sharedItem, kValueTransformSeq, kRescaleSlope));
      const std::vector<double> b = numbers(inGroups(frameItem, sharedItem, kValueTransformSeq, kRescaleIntercept));
      if (!a.empty() && a[0] != 0) s.slope = a[0];
      if (!b.empty()) s.intercept = b[0];
    }
    if (!s.hasPosition) setGeometry(s, d.find(kPosition), d.find(kOrientation), d.find(kPixelSpacing));
    const std::vector<double> a = numbers(d.find(kRescaleSlope)), b = numbers(d.find(kRescaleIntercept));
    if (!a.empty() && a[0] != 0 && s.slope == 1) s.slope = a[0];
    if (!b.empty() && s.intercept == 0) s.intercept = b[0];
  }
  return out;
}

void convertSlice(const Slice& s, const PixelFormat& f, float* dst) {
  const std::size_t n = std::size_t(f.rows) * f.columns;
  const int bytes = f.bitsAllocated / 8;
  const bool big = s.file->bigEndian;
  const int unused = f.bitsAllocated - f.bitsStored;
  for (std::size_t i = 0; i < n; ++i) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.pixels + i * bytes);
    std::uint32_t raw = 0;
    for (int b = 0; b < bytes; ++b) raw |= std::uint32_t(p[big ? bytes - 1 - b : b]) << (8 * b);
    // Only the low bitsStored bits are the value; signed values are sign-extended from there.
    std::int64_t v;
    if (unused > 0) raw &= (std::uint32_t(1) << f.bitsStored) - 1;
    if (f.isSigned && (raw >> (f.bitsStored - 1)) & 1) v = std::int64_t(raw) - (std::int64_t(1) << f.bitsStored);
    else v = std::int64_t(raw);
    dst[i] = float(double(v) * s.slope + s.intercept);
  }
}

ImageRead assemble(std::vector<Slice>& slices, const PixelFormat& format, double sliceGap, const std::string& name) {
  ImageRead out;
  const bool positioned = std::all_of(slices.begin(), slices.end(), [](const Slice& s) { return s.hasPosition; });
  const Vec3 normal = slices[0].rowDirection.cross(slices[0].columnDirection).normalized();
  for (const Slice& s : slices)
    if ((s.rowDirection - slices[0].rowDirection).norm() > 1e-3 || (s.columnDirection - slices[0].columnDirection).norm() > 1e-3)
      failInput(name, "the slices have different orientations (several series in one folder?)");
  if (positioned) {
    std::stable_sort(slices.begin(), slices.end(),
                     [&](const Slice& a, const Slice& b) { return normal.dot(a.position) < normal.dot(b.position); });
  } else {
    std::stable_sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.instance < b.instance; });
    out.warnings.push_back("the slices carry no ImagePositionPatient: they are stacked by instance number");
  }
  const std::size_t n = slices.size();
  Vec3 step = normal * (sliceGap > 0 ? sliceGap : 1.0);
  if (positioned && n > 1) {
    const Vec3 span = slices.back().position - slices.front().position;
    step = span / double(n - 1);
    double minGap = INFINITY, maxGap = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const double g = normal.dot(slices[k].position - slices[k - 1].position);
      minGap = std::min(minGap, g);
      maxGap = std::max(maxGap, g);
    }
    if (minGap < 1e-4 * std::max(1.0, maxGap))
      failInput(name, "two slices lie at the same position (several series or time points in one folder?)");
    if (maxGap - minGap > 0.01 * maxGap)
      out.warnings.push_back("the slices are unevenly spaced (gaps from " + util::formatDouble(minGap) + " to " +
                             util::formatDouble(maxGap) + " mm); the mean gap is used");
  } else if (n == 1 && sliceGap == 0) {
    out.warnings.push_back("a single slice without a slice thickness: its thickness is taken as 1 mm");
  }
  ImageVolume& im = out.image;
  im.dims = {format.columns, format.rows, int(n)};
  const std::size_t count = checkedVoxelCount({format.columns, format.rows, std::int64_t(n)}, name);
  im.voxels.resize(count);
  const std::size_t plane = std::size_t(format.rows) * format.columns;
  bool rescaled = false;
  for (std::size_t k = 0; k < n; ++k) {
    convertSlice(slices[k], format, im.voxels.data() + k * plane);
    rescaled = rescaled || slices[k].slope != 1 || slices[k].intercept != 0;
  }
  Eigen::Matrix3d linear;
  linear.col(0) = slices[0].rowDirection * slices[0].columnSpacing;  // along a row: the next column
  linear.col(1) = slices[0].columnDirection * slices[0].rowSpacing;
  linear.col(2) = step;
  setAffine(im, linear, slices[0].position, name);
  im.unit = "mm";
  if (!rescaled) {
    const SampleType type = format.bitsAllocated == 8    ? (format.isSigned ? SampleType::Int8 : SampleType::UInt8)
                            : format.bitsAllocated == 16 ? (format.isSigned ? SampleType::Int16 : SampleType::UInt16)
                                                         : (format.isSigned ? SampleType::Int32 : SampleType::UInt32);
    detectLabels(im, type);
  }
  return out;
}

}  // namespace

ImageRead readDicom(const std::filesystem::path& path) { return readDicomSeries({path}, displayName(path)); }

ImageRead readDicomSeries(const std::vector<std::filesystem::path>& paths, const std::string& name) {
  std::vector<std::unique_ptr<DicomFile>> files;
  std::vector<std::string> skipped;
  for (const auto& p : paths) {
    if (paths.size() > 1) {
      // In a folder, files that are not DICOM images (DICOMDIR, notes) are passed over.
      try {
        files.push_back(parseFile(p));
        if (!files.back()->data.find(kPixelData)) {
          files.pop_back();
          skipped.push_back(p.filename().string());
        }
      } catch (const InputError&) {
        skipped.push_back(p.filename().string());
      }
    } else {
      files.push_back(parseFile(p));
    }
  }
  if (files.empty()) failInput(name, "holds no readable DICOM image");
  // Slices by series; the largest series is read.
  std::map<std::string, std::vector<Slice>> bySeries;
  std::map<std::string, PixelFormat> formats;
  std::map<std::string, double> gaps;
  for (const auto& f : files) {
    PixelFormat format;
    std::string series;
    double gap = 0;
    std::vector<Slice> s = slicesOf(*f, format, series, gap);
    if (formats.count(series) && !(formats[series] == format))
      failInput(name, "the slices of series " + series.substr(0, 64) + " differ in size or pixel type");
    formats[series] = format;
    gaps[series] = std::max(gaps[series], gap);
    auto& list = bySeries[series];
    list.insert(list.end(), s.begin(), s.end());
  }
  auto best = std::max_element(bySeries.begin(), bySeries.end(),
                               [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
  ImageRead out = assemble(best->second, formats[best->first], gaps[best->first], name);
  if (bySeries.size() > 1)
    out.warnings.push_back("the folder holds " + std::to_string(bySeries.size()) + " series; the largest (" +
                           std::to_string(best->second.size()) + " slices) was read");
  if (!skipped.empty())
    out.warnings.push_back(std::to_string(skipped.size()) + " files that are not DICOM images were skipped (" + skipped[0] +
                           (skipped.size() > 1 ? ", ..." : "") + ")");
  return out;
}

}  // namespace bimesh::io
