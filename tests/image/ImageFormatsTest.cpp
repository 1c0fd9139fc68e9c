// NIfTI, MetaImage, VTK image data (XML and legacy STRUCTURED_POINTS), TIFF stacks and DICOM:
// files written by hand from the formats' definitions, the real volumes of shared/data, world
// coordinates of known voxels, writers read back, and bad files.

#include "Bytes.h"
#include "support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/image/ImageVolume.h>
#include <bimesh/io/MeshIO.h>

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>

using namespace bimesh;

namespace {

std::shared_ptr<const ImageVolume> readImage(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr) {
  ReadResult r = readFile(path);
  if (warnings) *warnings = r.warnings;
  auto image = r.data.get<ImageVolume>();
  EXPECT_TRUE(image) << path << " did not read as an image";
  return image;
}

using test::errorReading;

void expectRefused(const std::filesystem::path& path, const std::string& reason) {
  const std::string err = errorReading(path);
  EXPECT_NE(err.find(path.filename().string()), std::string::npos) << err;
  EXPECT_NE(err.find(reason), std::string::npos) << path.filename() << ": " << err;
}

// Checks that the voxel whose value is `value` lies at `world` (values are unique in the test
// images, so this holds whatever order a reader stores the voxels in).
void expectVoxelAt(const ImageVolume& im, float value, const Vec3& world, double tolerance = 1e-5) {
  for (int k = 0; k < im.dims[2]; ++k)
    for (int j = 0; j < im.dims[1]; ++j)
      for (int i = 0; i < im.dims[0]; ++i)
        if (im.at(i, j, k) == value) {
          EXPECT_LT((im.worldPoint(i, j, k) - world).norm(), tolerance)
              << "voxel of value " << value << " is at " << im.worldPoint(i, j, k).transpose() << ", expected "
              << world.transpose();
          return;
        }
  ADD_FAILURE() << "no voxel has the value " << value;
}

float code(int i, int j, int k) { return float(i + 10 * j + 100 * k); }

void gzipTo(const std::filesystem::path& path, const std::string& bytes) {
  gzFile f = gzopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  gzwrite(f, bytes.data(), unsigned(bytes.size()));
  gzclose(f);
}

// ---------------------------------------------------------------------------------------------
// NIfTI-1, from the header layout of nifti1.h.

struct NiftiSpec {
  std::array<int, 3> n{4, 3, 2};
  std::array<float, 3> pixdim{1.5f, 2.0f, 2.5f};
  float qfac = 1;
  int qformCode = 0, sformCode = 0;
  std::array<float, 3> quaternion{0, 0, 0};
  std::array<float, 3> qoffset{0, 0, 0};
  std::array<std::array<float, 4>, 3> srow{};
  short datatype = 16;  // float32
  short intent = 0;
  float slope = 0, intercept = 0;
};

std::string niftiBytes(const NiftiSpec& s) {
  test::Bytes b;
  b.at<std::int32_t>(0, 348);
  b.at<std::int16_t>(40, 3);
  for (int a = 0; a < 3; ++a) b.at<std::int16_t>(42 + 2 * a, std::int16_t(s.n[a]));
  b.at<std::int16_t>(48, 1).at<std::int16_t>(50, 1).at<std::int16_t>(52, 1).at<std::int16_t>(54, 1);
  b.at<std::int16_t>(68, s.intent);
  b.at<std::int16_t>(70, s.datatype);
  const int bytes = s.datatype == 2 ? 1 : 4;
  b.at<std::int16_t>(72, std::int16_t(8 * bytes));
  b.at<float>(76, s.qfac);
  for (int a = 0; a < 3; ++a) b.at<float>(80 + 4 * a, s.pixdim[a]);
  b.at<float>(108, 352);
  b.at<float>(112, s.slope).at<float>(116, s.intercept);
  b.at<std::uint8_t>(123, 2);  // mm
  b.at<std::int16_t>(252, std::int16_t(s.qformCode)).at<std::int16_t>(254, std::int16_t(s.sformCode));
  for (int a = 0; a < 3; ++a) {
    b.at<float>(256 + 4 * a, s.quaternion[a]);
    b.at<float>(268 + 4 * a, s.qoffset[a]);
    for (int c = 0; c < 4; ++c) b.at<float>(280 + 16 * a + 4 * c, s.srow[a][c]);
  }
  b.textAt(344, std::string("n+1\0", 4));
  b.pad(352);
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        if (bytes == 1) b.put<std::uint8_t>(std::uint8_t((i + j + k) % 3));
        else b.put<float>(code(i, j, k));
      }
  return b.data;
}

Vec3 sformWorld(const NiftiSpec& s, int i, int j, int k) {
  Vec3 w;
  for (int a = 0; a < 3; ++a) w[a] = s.srow[a][0] * i + s.srow[a][1] * j + s.srow[a][2] * k + s.srow[a][3];
  return w;
}

Vec3 qformWorld(const NiftiSpec& s, int i, int j, int k) {
  const double b = s.quaternion[0], c = s.quaternion[1], d = s.quaternion[2];
  const double a = std::sqrt(std::max(0.0, 1 - b * b - c * c - d * d));
  Eigen::Matrix3d r;
  r << a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),  //
      2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b),   //
      2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b;
  const Vec3 scaled(s.pixdim[0] * i, s.pixdim[1] * j, s.qfac * s.pixdim[2] * k);
  return r * scaled + Vec3(s.qoffset[0], s.qoffset[1], s.qoffset[2]);
}

}  // namespace

TEST(Nifti, SformWithRotationAndMirrorGivesWorldCoordinates) {
  const auto dir = test::scratchDir("nifti-sform");
  NiftiSpec s;
  s.sformCode = 2;
  const double t = 30 * M_PI / 180;
  // Mirrored x, rotated 30 degrees about z, anisotropic voxels, an offset.
  s.srow = {{{float(-1.5 * std::cos(t)), float(-2.0 * std::sin(t)), 0.0f, 10.0f},
             {float(-1.5 * std::sin(t)), float(2.0 * std::cos(t)), 0.0f, -20.0f},
             {0.0f, 0.0f, 2.5f, 5.0f}}};
  test::writeText(dir / "sform.nii", niftiBytes(s));
  auto im = readImage(dir / "sform.nii");
  ASSERT_TRUE(im);
  EXPECT_EQ(im->unit, "mm");
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) expectVoxelAt(*im, code(i, j, k), sformWorld(s, i, j, k));
  gzipTo(dir / "sform.nii.gz", niftiBytes(s));
  auto gz = readImage(dir / "sform.nii.gz");
  ASSERT_TRUE(gz);
  expectVoxelAt(*gz, code(3, 2, 1), sformWorld(s, 3, 2, 1));
}

TEST(Nifti, QformWithNegativeQfacGivesWorldCoordinates) {
  const auto dir = test::scratchDir("nifti-qform");
  NiftiSpec s;
  s.qformCode = 1;
  s.qfac = -1;
  s.quaternion = {0, 0, float(std::sin(M_PI / 4))};  // 90 degrees about z
  s.qoffset = {3, -4, 12};
  test::writeText(dir / "qform.nii", niftiBytes(s));
  auto im = readImage(dir / "qform.nii");
  ASSERT_TRUE(im);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) expectVoxelAt(*im, code(i, j, k), qformWorld(s, i, j, k), 1e-4);
}

TEST(Nifti, LabelIntentAndScaling) {
  const auto dir = test::scratchDir("nifti-label");
  NiftiSpec s;
  s.datatype = 2;
  s.intent = 1002;
  test::writeText(dir / "labels.nii", niftiBytes(s));
  auto labels = readImage(dir / "labels.nii");
  ASSERT_TRUE(labels);
  EXPECT_TRUE(labels->isLabelImage);
  NiftiSpec scaled;
  scaled.slope = 2;
  scaled.intercept = -1;
  test::writeText(dir / "scaled.nii", niftiBytes(scaled));
  auto im = readImage(dir / "scaled.nii");
  ASSERT_TRUE(im);
  EXPECT_FLOAT_EQ(im->voxels.back(), 2 * code(3, 2, 1) - 1);
}

TEST(Nifti, BadFilesAreRefusedWithTheReason) {
  const auto dir = test::scratchDir("nifti-bad");
  const std::string good = niftiBytes(NiftiSpec{});
  test::writeText(dir / "truncated.nii", good.substr(0, good.size() - 5));
  expectRefused(dir / "truncated.nii", "truncated");
  test::writeText(dir / "short.nii", good.substr(0, 200));
  expectRefused(dir / "short.nii", "too short");
  test::writeText(dir / "notnifti.nii", std::string(400, 'a'));
  expectRefused(dir / "notnifti.nii", "not a NIfTI");
  std::string zeroDim = good;
  zeroDim[42] = 0;
  test::writeText(dir / "zero.nii", zeroDim);
  expectRefused(dir / "zero.nii", "not positive");
  NiftiSpec rgb;
  rgb.datatype = 128;
  test::writeText(dir / "rgb.nii", niftiBytes(rgb));
  expectRefused(dir / "rgb.nii", "several values per voxel");
  gzipTo(dir / "cut.nii.gz", good.substr(0, good.size() - 20));
  expectRefused(dir / "cut.nii.gz", "truncated");
  test::writeText(dir / "garbage.nii.gz", std::string("\x1f\x8b garbage that is not deflate data at all", 40));
  EXPECT_FALSE(errorReading(dir / "garbage.nii.gz").empty());
}

TEST(Nifti, TorsoLabelImage) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  auto im = readImage(data / "volume/niivue_torsoLabel.nii.gz");
  ASSERT_TRUE(im);
  EXPECT_EQ(im->dims, (std::array<int, 3>{384, 320, 89}));
  EXPECT_TRUE(im->spacing.isApprox(Vec3(0.782, 0.782, 5.0), 1e-5));
  EXPECT_TRUE(im->isLabelImage);
  float hi = 0;
  for (float v : im->voxels) hi = std::max(hi, v);
  EXPECT_EQ(hi, 11.0f);
  // The header's qform/sform offset is the world position of voxel (0, 0, 0).
  EXPECT_TRUE(im->worldPoint(0, 0, 0).isApprox(Vec3(-134.125, -146.027, 1184), 1e-4));
}

// ---------------------------------------------------------------------------------------------
// MetaImage

TEST(MetaImage, DetachedDataWithHeaderSizeByteOrderAndTransform) {
  const auto dir = test::scratchDir("meta-detached");
  test::Bytes raw(true);  // big endian
  raw.text("skip me, ok!");  // 12 bytes the header says to skip
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) raw.put<std::int16_t>(std::int16_t(code(i, j, k)));
  test::writeText(dir / "data.bin", raw.data);
  test::writeText(dir / "image.mhd",
                  "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\nElementByteOrderMSB = True\n"
                  "HeaderSize = 12\nElementSpacing = 0.5 1 2\nOffset = 10 20 30\n"
                  "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nElementDataFile = data.bin\n");
  auto im = readImage(dir / "image.mhd");
  ASSERT_TRUE(im);
  // Axis 0 runs along +y, axis 1 along -x (ITK lists each axis's direction in turn).
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        expectVoxelAt(*im, code(i, j, k), Vec3(10 - 1.0 * j, 20 + 0.5 * i, 30 + 2.0 * k));
}

TEST(MetaImage, CompressedInlineDataAndHeaderSizeMinusOne) {
  const auto dir = test::scratchDir("meta-inline");
  test::Bytes voxels;
  for (int n = 0; n < 24; ++n) voxels.put<float>(float(n) * 0.25f);
  std::string packed(compressBound(uLong(voxels.data.size())), '\0');
  uLongf packedSize = uLongf(packed.size());
  ASSERT_EQ(compress(reinterpret_cast<Bytef*>(packed.data()), &packedSize, reinterpret_cast<const Bytef*>(voxels.data.data()),
                     uLong(voxels.data.size())),
            Z_OK);
  packed.resize(packedSize);
  const std::string header = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_FLOAT\nCompressedData = True\n"
                             "CompressedDataSize = " + std::to_string(packed.size()) + "\nElementDataFile = LOCAL\n";
  test::writeText(dir / "packed.mha", header + packed);
  auto im = readImage(dir / "packed.mha");
  ASSERT_TRUE(im);
  EXPECT_EQ(im->at(3, 2, 1), 23 * 0.25f);
  test::writeText(dir / "cut.mha", header + packed.substr(0, packed.size() / 2));
  expectRefused(dir / "cut.mha", "truncated");
  // HeaderSize = -1: the voxels are the last bytes of the data file.
  test::writeText(dir / "tail.raw", "whatever comes first" + voxels.data);
  test::writeText(dir / "tail.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_FLOAT\nHeaderSize = -1\nElementDataFile = tail.raw\n");
  auto tail = readImage(dir / "tail.mhd");
  ASSERT_TRUE(tail);
  EXPECT_EQ(tail->at(1, 0, 0), 0.25f);
}

TEST(MetaImage, BadFilesAreRefusedWithTheReason) {
  const auto dir = test::scratchDir("meta-bad");
  const std::string base = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n";
  test::writeText(dir / "missing.mhd", base + "ElementDataFile = nowhere.raw\n");
  expectRefused(dir / "missing.mhd", "does not exist");
  test::writeText(dir / "short.mha", base + "ElementDataFile = LOCAL\n" + std::string(10, 'x'));
  expectRefused(dir / "short.mha", "truncated");
  test::writeText(dir / "type.mha", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_STRANGE\nElementDataFile = LOCAL\n");
  expectRefused(dir / "type.mha", "ElementType");
  test::writeText(dir / "nodims.mha", "NDims = 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  expectRefused(dir / "nodims.mha", "DimSize");
  test::writeText(dir / "size.mha", "NDims = 3\nDimSize = 4 -3 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  expectRefused(dir / "size.mha", "not positive");
  test::writeText(dir / "colour.mha", base + "ElementNumberOfChannels = 3\nElementDataFile = LOCAL\n" + std::string(72, 'x'));
  expectRefused(dir / "colour.mha", "channels");
  test::writeText(dir / "skip.mhd", base + "HeaderSize = 1000\nElementDataFile = skip.raw\n");
  test::writeText(dir / "skip.raw", std::string(24, 'x'));
  expectRefused(dir / "skip.mhd", "HeaderSize");
  test::writeText(dir / "garbage.mha", "\x01\x02\x03 binary junk without any header\n");
  EXPECT_FALSE(errorReading(dir / "garbage.mha").empty());
}

TEST(MetaImage, RealFilesWithHeaderSizeAndCompressedTransform) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  // densityMap1.mhd: detached data, HeaderSize = 12.
  auto density = readImage(data / "volume/matimage_densityMap1/densityMap1.mhd");
  ASSERT_TRUE(density);
  EXPECT_EQ(density->dims, (std::array<int, 3>{20, 40, 40}));
  const std::string raw = test::readText(data / "volume/matimage_densityMap1/densityMap1.vm");
  float first, later;
  std::memcpy(&first, raw.data() + 12, 4);
  std::memcpy(&later, raw.data() + 12 + 4 * (3 + 20 * (5 + 40 * 7)), 4);
  EXPECT_EQ(density->at(0, 0, 0), first);
  EXPECT_EQ(density->at(3, 5, 7), later);
  EXPECT_TRUE(density->worldPoint(1, 1, 1).isApprox(Vec3(-3872.37 + 385.05, -4680.01 + 431.10, 2768.19 + 429.64), 1e-9));

  // mha.mha: zlib-compressed inline data, TransformMatrix = diag(1, -1, 1).
  auto mr = readImage(data / "volume/niivue_mha.mha");
  ASSERT_TRUE(mr);
  EXPECT_EQ(mr->dims, (std::array<int, 3>{64, 64, 37}));
  EXPECT_TRUE(mr->direction.isApprox(Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix()));
  EXPECT_TRUE(mr->worldPoint(2, 3, 4).isApprox(Vec3(-108.281 + 2 * 3.4375, 82.3795 - 3 * 3.4375, -47.8356 + 4 * 3.8), 1e-6));
  const std::string file = test::readText(data / "volume/niivue_mha.mha");
  const std::size_t start = file.find("ElementDataFile = LOCAL\n") + 24;
  std::string voxels(64 * 64 * 37 * 2, '\0');
  uLongf size = uLongf(voxels.size());
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(voxels.data()), &size, reinterpret_cast<const Bytef*>(file.data() + start),
                       uLong(file.size() - start)),
            Z_OK);
  std::int16_t v;
  std::memcpy(&v, voxels.data() + 2 * (32 + 64 * (30 + 64 * 18)), 2);
  EXPECT_EQ(mr->at(32, 30, 18), float(v));
}

// ---------------------------------------------------------------------------------------------
// VTK image data

TEST(VtkImage, LegacyStructuredPointsAreAnImage) {
  const auto dir = test::scratchDir("vtk-points");
  std::string text = "# vtk DataFile Version 3.0\ndensity\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 2\n"
                     "ORIGIN 1 2 3\nSPACING 0.5 1 2\nPOINT_DATA 12\nSCALARS density float 1\nLOOKUP_TABLE default\n";
  for (int n = 0; n < 12; ++n) text += std::to_string(n * 3) + "\n";
  test::writeText(dir / "points.vtk", text);
  ReadResult r = readFile(dir / "points.vtk");
  auto im = r.data.get<ImageVolume>();
  ASSERT_TRUE(im);
  EXPECT_EQ(im->dims, (std::array<int, 3>{3, 2, 2}));
  EXPECT_EQ(im->at(2, 1, 1), 33.0f);
  EXPECT_TRUE(im->worldPoint(2, 1, 1).isApprox(Vec3(2, 3, 5)));
  test::writeText(dir / "cut.vtk", text.substr(0, text.size() - 12));
  EXPECT_NE(errorReading(dir / "cut.vtk").find("cut.vtk"), std::string::npos);
  // A legacy mesh still reads as a mesh.
  writeFile(dir / "mesh.vtk", Data(std::make_shared<const SurfaceMesh>(buildSurfaceMesh(test::cubeSurface()))));
  EXPECT_TRUE(readFile(dir / "mesh.vtk").data.get<SurfaceMesh>());
}

// ---------------------------------------------------------------------------------------------
// TIFF, classic little-endian, uncompressed 8-bit pages.

namespace {

std::string tiffBytes(int width, int height, int pages, int firstPage = 0) {
  test::Bytes b;
  b.text("II").put<std::uint16_t>(42).put<std::uint32_t>(8);
  for (int p = 0; p < pages; ++p) {
    const std::uint32_t ifd = std::uint32_t(b.data.size());
    const std::uint16_t entries = 10;
    const std::uint32_t pixels = ifd + 2 + 12 * entries + 4;
    const std::uint32_t next = p + 1 < pages ? pixels + std::uint32_t(width * height) : 0;
    b.put<std::uint16_t>(entries);
    auto entry = [&](std::uint16_t tag, std::uint16_t type, std::uint32_t value) {
      b.put<std::uint16_t>(tag).put<std::uint16_t>(type).put<std::uint32_t>(1);
      if (type == 3) b.put<std::uint16_t>(std::uint16_t(value)).put<std::uint16_t>(0);
      else b.put<std::uint32_t>(value);
    };
    entry(256, 4, width);
    entry(257, 4, height);
    entry(258, 3, 8);
    entry(259, 3, 1);
    entry(262, 3, 1);
    entry(273, 4, pixels);
    entry(277, 3, 1);
    entry(278, 4, height);
    entry(279, 4, width * height);
    entry(284, 3, 1);
    b.put<std::uint32_t>(next);
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i) b.put<std::uint8_t>(std::uint8_t(i + 10 * j + 50 * (p + firstPage)));
  }
  return b.data;
}

}  // namespace

TEST(Tiff, MultiPageFileAndFolderOfSlices) {
  const auto dir = test::scratchDir("tiff");
  test::writeText(dir / "stack.tif", tiffBytes(4, 3, 3));
  auto stack = readImage(dir / "stack.tif");
  ASSERT_TRUE(stack);
  EXPECT_EQ(stack->dims, (std::array<int, 3>{4, 3, 3}));
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) ASSERT_EQ(stack->at(i, j, k), float(i + 10 * j + 50 * k)) << i << " " << j << " " << k;
  const auto slices = dir / "slices";
  std::filesystem::create_directories(slices);
  for (int k = 0; k < 3; ++k) test::writeText(slices / ("slice_00" + std::to_string(k) + ".tif"), tiffBytes(4, 3, 1, k));
  ReadResult r = readFile(slices);
  auto folder = r.data.get<ImageVolume>();
  ASSERT_TRUE(folder);
  EXPECT_EQ(r.format, "TIFF slices");
  EXPECT_EQ(folder->voxels, stack->voxels);
  for (std::size_t cut : {300u, 290u, 140u, 20u}) {  // in a directory, in the pixels, between pages
    test::writeText(dir / "cut.tif", tiffBytes(4, 3, 3).substr(0, cut));
    expectRefused(dir / "cut.tif", "truncated");
  }
  test::writeText(dir / "fake.tif", "not a tiff at all");
  expectRefused(dir / "fake.tif", "not a TIFF");
}

TEST(Tiff, RealMultiPageStack) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  auto im = readImage(data / "volume/matimage_ratBrainMri_BRNOR39e5p1stack.tif");
  ASSERT_TRUE(im);
  EXPECT_EQ(im->dims, (std::array<int, 3>{96, 96, 96}));
}

// ---------------------------------------------------------------------------------------------
// DICOM, implicit VR little endian slices written element by element.

namespace {

struct DicomSlice {
  Vec3 position;
  std::string orientation = "0\\1\\0\\-1\\0\\0";  // rows run along +y, columns along -x
  std::string spacing = "0.5\\0.25";             // between rows, between columns
  int instance = 1;
  bool preamble = false;
  std::string transferSyntax = "1.2.840.10008.1.2";
  std::size_t cutPixels = 0;
};

std::string dicomBytes(const DicomSlice& s, int rows, int columns, int sliceIndex) {
  test::Bytes b;
  auto element = [&](std::uint16_t g, std::uint16_t e, const std::string& value) {
    std::string v = value;
    if (v.size() % 2) v += ' ';
    b.put<std::uint16_t>(g).put<std::uint16_t>(e).put<std::uint32_t>(std::uint32_t(v.size())).text(v);
  };
  auto us = [&](std::uint16_t g, std::uint16_t e, std::uint16_t value) {
    b.put<std::uint16_t>(g).put<std::uint16_t>(e).put<std::uint32_t>(2).put<std::uint16_t>(value);
  };
  if (s.preamble) {
    b.pad(128).text("DICM");
    std::string syntax = s.transferSyntax;
    if (syntax.size() % 2) syntax += '\0';
    b.put<std::uint16_t>(2).put<std::uint16_t>(0x10).text("UI").put<std::uint16_t>(std::uint16_t(syntax.size())).text(syntax);
  }
  auto ds = [](const Vec3& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6f\\%.6f\\%.6f", p.x(), p.y(), p.z());
    return std::string(buf);
  };
  element(0x0008, 0x0060, "MR");
  element(0x0020, 0x000E, "1.2.3.4.5");
  element(0x0020, 0x0013, std::to_string(s.instance));
  element(0x0020, 0x0032, ds(s.position));
  element(0x0020, 0x0037, s.orientation);
  us(0x0028, 0x0002, 1);
  us(0x0028, 0x0010, std::uint16_t(rows));
  us(0x0028, 0x0011, std::uint16_t(columns));
  element(0x0028, 0x0030, s.spacing);
  us(0x0028, 0x0100, 16);
  us(0x0028, 0x0101, 12);
  us(0x0028, 0x0103, 0);
  element(0x0028, 0x1052, "-10");
  element(0x0028, 0x1053, "2");
  test::Bytes pixels;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) pixels.put<std::uint16_t>(std::uint16_t(c + 10 * r + 100 * sliceIndex) | 0xF000);  // high bits are not stored
  b.put<std::uint16_t>(0x7FE0).put<std::uint16_t>(0x0010).put<std::uint32_t>(std::uint32_t(pixels.data.size()));
  b.text(pixels.data.substr(0, pixels.data.size() - s.cutPixels));
  return b.data;
}

}  // namespace

TEST(Dicom, SeriesIsSortedAlongTheNormalWithOrientationAndRescale) {
  const auto dir = test::scratchDir("dicom-series");
  const auto series = dir / "series";
  std::filesystem::create_directories(series);
  // File names in the opposite order of the positions along the normal (+z for these axes).
  for (int k = 0; k < 3; ++k) {
    DicomSlice s;
    s.position = Vec3(5, -2, 7 + 3.0 * k);
    s.instance = 3 - k;
    s.preamble = k == 1;
    if (k == 1) s.transferSyntax = "1.2.840.10008.1.2";
    test::writeText(series / ("img" + std::to_string(3 - k) + ".dcm"), dicomBytes(s, 2, 4, k));
  }
  test::writeText(series / "README", "not a DICOM file");
  std::vector<std::string> warnings;
  ReadResult r = readFile(series);
  auto im = r.data.get<ImageVolume>();
  ASSERT_TRUE(im);
  EXPECT_EQ(im->dims, (std::array<int, 3>{4, 2, 3}));
  EXPECT_EQ(im->unit, "mm");
  for (int k = 0; k < 3; ++k)
    for (int row = 0; row < 2; ++row)
      for (int col = 0; col < 4; ++col) {
        // Stored 12 bits, slope 2, intercept -10.
        const float value = float(2 * (col + 10 * row + 100 * k) - 10);
        // Next column: + column spacing along the row direction (+y); next row: + row spacing along -x.
        expectVoxelAt(*im, value, Vec3(5 - 0.5 * row, -2 + 0.25 * col, 7 + 3.0 * k));
      }
  bool skipped = false;
  for (const auto& w : r.warnings) skipped = skipped || w.find("not DICOM") != std::string::npos;
  EXPECT_TRUE(skipped);
}

TEST(Dicom, BadFilesAreRefusedWithTheReason) {
  const auto dir = test::scratchDir("dicom-bad");
  DicomSlice s;
  s.cutPixels = 6;
  test::writeText(dir / "cut.dcm", dicomBytes(s, 2, 4, 0));
  expectRefused(dir / "cut.dcm", "truncated");
  DicomSlice jpeg;
  jpeg.preamble = true;
  jpeg.transferSyntax = "1.2.840.10008.1.2.4.50";
  test::writeText(dir / "jpeg.dcm", dicomBytes(jpeg, 2, 4, 0));
  expectRefused(dir / "jpeg.dcm", "compressed");
  test::writeText(dir / "junk.dcm", std::string(300, 'z'));
  expectRefused(dir / "junk.dcm", "not a DICOM");
  std::string header = dicomBytes(DicomSlice{}, 2, 4, 0);
  test::writeText(dir / "inside.dcm", header.substr(0, 30));
  EXPECT_FALSE(errorReading(dir / "inside.dcm").empty());
}

TEST(Dicom, RealSeriesAndEnhancedMultiFrame) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  auto series = readImage(data / "volume/niivue_dicom_series_VS-SEG-001");
  ASSERT_TRUE(series);
  EXPECT_EQ(series->dims, (std::array<int, 3>{512, 512, 3}));
  EXPECT_NEAR(series->spacing[0], 0.410156, 1e-6);
  EXPECT_NEAR(series->spacing[2], 1.5, 1e-4);
  EXPECT_TRUE(series->worldPoint(0, 0, 0).isApprox(Vec3(-106.327, -123.074, -92.0007), 1e-5));
  auto enhanced = readImage(data / "volume/niivue_enh_multiframe.dcm");
  ASSERT_TRUE(enhanced);
  EXPECT_EQ(enhanced->dims, (std::array<int, 3>{64, 64, 6}));
  EXPECT_GT(enhanced->spacing[2], 0);
  float hi = 0;
  for (float v : enhanced->voxels) hi = std::max(hi, v);
  EXPECT_GT(hi, 0);
}

// ---------------------------------------------------------------------------------------------
// Writers: what is written reads back with the same voxels and world coordinates.

TEST(ImageWriters, WrittenImagesReadBack) {
  const auto dir = test::scratchDir("image-write");
  ImageVolume im;
  im.dims = {5, 4, 3};
  im.spacing = Vec3(0.5, 0.75, 2.0);
  im.origin = Vec3(-3, 4, 12.5);
  im.direction = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  im.unit = "mm";
  for (std::size_t n = 0; n < im.voxelCount(); ++n) im.voxels.push_back(float(n) * 0.5f - 3);
  const Data data(std::make_shared<const ImageVolume>(im));
  for (const char* ext : {".nii", ".nii.gz", ".mha", ".mhd", ".vti"}) {
    const auto path = dir / (std::string("rotated") + ext);
    writeFile(path, data);
    auto back = readImage(path);
    ASSERT_TRUE(back) << ext;
    ASSERT_EQ(back->voxels.size(), im.voxels.size()) << ext;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) expectVoxelAt(*back, im.at(i, j, k), im.worldPoint(i, j, k), 1e-4);
  }
  // MRC holds axis-aligned maps only.
  EXPECT_THROW(writeFile(dir / "rotated.mrc", data), InputError);
  ImageVolume map = im;
  map.direction.setIdentity();
  map.unit = "Å";
  writeFile(dir / "map.mrc", Data(std::make_shared<const ImageVolume>(map)));
  auto back = readImage(dir / "map.mrc");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->voxels, map.voxels);
  EXPECT_TRUE(back->worldPoint(4, 3, 2).isApprox(map.worldPoint(4, 3, 2)));
  // Label images stay label images.
  ImageVolume labels = map;
  for (float& v : labels.voxels) v = float(int(std::abs(v)) % 4);
  labels.isLabelImage = true;
  for (const char* ext : {".nii", ".mha"}) {
    writeFile(dir / (std::string("labels") + ext), Data(std::make_shared<const ImageVolume>(labels)));
    auto l = readImage(dir / (std::string("labels") + ext));
    ASSERT_TRUE(l);
    EXPECT_TRUE(l->isLabelImage) << ext;
    EXPECT_EQ(l->voxels, labels.voxels) << ext;
  }
}

TEST(ImageReaders, EmptyAndGarbageFilesNeverCrash) {
  const auto dir = test::scratchDir("image-garbage");
  std::string garbage;
  for (int n = 0; n < 5000; ++n) garbage += char((n * 7919) % 251);
  for (const char* ext : {".mrc", ".map", ".nii", ".nii.gz", ".mha", ".mhd", ".vti", ".tif", ".dcm"}) {
    const auto empty = dir / (std::string("empty") + ext);
    test::writeText(empty, "");
    EXPECT_FALSE(errorReading(empty).empty()) << ext;
    const auto junk = dir / (std::string("junk") + ext);
    test::writeText(junk, garbage);
    EXPECT_FALSE(errorReading(junk).empty()) << ext;
  }
}
