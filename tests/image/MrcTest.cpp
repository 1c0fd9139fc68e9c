// MRC/CCP4 maps: modes, byte orders, axis orders, cells, origins, extended headers, statistics,
// the real EMDB maps, and bad files.

#include "Bytes.h"
#include "support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/image/ImageVolume.h>
#include <bimesh/io/MeshIO.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace bimesh;

namespace {

struct MrcSpec {
  std::array<int, 3> n{3, 4, 5};
  int mode = 2;
  std::array<int, 3> start{0, 0, 0};
  std::array<int, 3> sampling{0, 0, 0};  // 0: n permuted to X, Y, Z
  std::array<float, 3> cell{0, 0, 0};    // 0: 1.5 Å per voxel
  std::array<float, 3> angles{90, 90, 90};
  std::array<int, 3> axes{1, 2, 3};
  std::array<float, 3> origin{0, 0, 0};
  int extended = 0;
  bool bigEndian = false;
  float mean = 0, rms = -1;
};

// Value of voxel (column, row, section) in the test maps.
float valueAt(int c, int r, int s) { return float(c + 10 * r + 100 * s); }

std::string mrcBytes(const MrcSpec& s) {
  test::Bytes b(s.bigEndian);
  std::array<int, 3> m = s.sampling;
  std::array<float, 3> cell = s.cell;
  for (int a = 0; a < 3; ++a) {
    const int axis = s.axes[a] - 1;
    if (m[axis] == 0) m[axis] = s.n[a];
    if (cell[axis] == 0) cell[axis] = 1.5f * m[axis];
  }
  for (int a = 0; a < 3; ++a) {
    b.at<std::int32_t>(4 * a, s.n[a]);
    b.at<std::int32_t>(16 + 4 * a, s.start[a]);
    b.at<std::int32_t>(28 + 4 * a, m[a]);
    b.at<float>(40 + 4 * a, cell[a]);
    b.at<float>(52 + 4 * a, s.angles[a]);
    b.at<std::int32_t>(64 + 4 * a, s.axes[a]);
    b.at<float>(196 + 4 * a, s.origin[a]);
  }
  b.at<std::int32_t>(12, s.mode);
  b.at<float>(76, 0).at<float>(80, 1000).at<float>(84, s.mean);
  b.at<std::int32_t>(92, s.extended);
  b.textAt(208, "MAP ");
  b.at<std::uint8_t>(212, s.bigEndian ? 0x11 : 0x44).at<std::uint8_t>(213, s.bigEndian ? 0x11 : 0x44);
  b.at<float>(216, s.rms);
  b.pad(1024 + std::size_t(s.extended));
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        const float v = valueAt(i, j, k);
        switch (s.mode) {
          case 0: b.put<std::int8_t>(std::int8_t(int(v) % 100)); break;
          case 1: b.put<std::int16_t>(std::int16_t(v - 200)); break;
          case 6: b.put<std::uint16_t>(std::uint16_t(v + 40000)); break;
          case 12: b.put<std::uint16_t>(0x3C00);  // float16 1.0
            break;
          default: b.put<float>(v); break;
        }
      }
  return b.data;
}

std::shared_ptr<const ImageVolume> readMap(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr) {
  ReadResult r = readFile(path);
  if (warnings) *warnings = r.warnings;
  auto image = r.data.get<ImageVolume>();
  EXPECT_TRUE(image) << path;
  return image;
}

using test::errorReading;

}  // namespace

TEST(Mrc, ModesGiveTheStoredValues) {
  const auto dir = test::scratchDir("mrc-modes");
  for (int mode : {0, 1, 2, 6, 12}) {
    MrcSpec s;
    s.mode = mode;
    const auto path = dir / ("mode" + std::to_string(mode) + ".mrc");
    test::writeText(path, mrcBytes(s));
    auto im = readMap(path);
    ASSERT_TRUE(im);
    EXPECT_EQ(im->dims, (std::array<int, 3>{3, 4, 5}));
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i) {
          const float v = valueAt(i, j, k);
          const float expected = mode == 0 ? float(int(v) % 100) : mode == 1 ? v - 200 : mode == 6 ? v + 40000 : mode == 12 ? 1.0f : v;
          ASSERT_EQ(im->at(i, j, k), expected) << "mode " << mode << " voxel " << i << " " << j << " " << k;
        }
    EXPECT_EQ(im->unit, "Å");
  }
}

TEST(Mrc, BigEndianMapsReadTheSame) {
  const auto dir = test::scratchDir("mrc-endian");
  MrcSpec s;
  s.bigEndian = true;
  s.mode = 1;
  test::writeText(dir / "big.map", mrcBytes(s));
  s.bigEndian = false;
  test::writeText(dir / "little.map", mrcBytes(s));
  auto big = readMap(dir / "big.map"), little = readMap(dir / "little.map");
  ASSERT_TRUE(big && little);
  EXPECT_EQ(big->voxels, little->voxels);
  EXPECT_EQ(big->spacing, little->spacing);
}

TEST(Mrc, NoMachineStampTakesTheByteOrderThatMakesSense) {
  const auto dir = test::scratchDir("mrc-nostamp");
  MrcSpec s;
  s.bigEndian = true;
  std::string bytes = mrcBytes(s);
  bytes[212] = bytes[213] = 0;
  test::writeText(dir / "old.ccp4", bytes);
  auto im = readMap(dir / "old.ccp4");
  ASSERT_TRUE(im);
  EXPECT_EQ(im->at(2, 3, 4), valueAt(2, 3, 4));
}

TEST(Mrc, AxisOrderCellAndStartGiveWorldCoordinates) {
  const auto dir = test::scratchDir("mrc-axes");
  MrcSpec s;
  s.n = {3, 4, 5};             // columns, rows, sections
  s.axes = {3, 1, 2};          // columns along Z, rows along X, sections along Y
  s.sampling = {8, 10, 6};     // MX, MY, MZ
  s.cell = {16.0f, 5.0f, 3.0f};  // voxel: X 2 Å, Y 0.5 Å, Z 0.5 Å
  s.start = {1, -2, 3};        // first column, row, section
  test::writeText(dir / "axes.mrc", mrcBytes(s));
  auto im = readMap(dir / "axes.mrc");
  ASSERT_TRUE(im);
  // Voxel (c, r, s) lies at X = (r + start_r) * 2, Y = (s + start_s) * 0.5, Z = (c + start_c) * 0.5.
  for (auto [c, r, sec] : {std::array<int, 3>{0, 0, 0}, {2, 3, 4}, {1, 2, 0}}) {
    const Vec3 w = im->worldPoint(c, r, sec);
    EXPECT_NEAR(w.x(), (r - 2) * 2.0, 1e-6);
    EXPECT_NEAR(w.y(), (sec + 3) * 0.5, 1e-6);
    EXPECT_NEAR(w.z(), (c + 1) * 0.5, 1e-6);
    EXPECT_EQ(im->at(c, r, sec), valueAt(c, r, sec));
  }
}

TEST(Mrc, HeaderOriginWinsOverStartIndices) {
  const auto dir = test::scratchDir("mrc-origin");
  MrcSpec s;
  s.start = {5, 5, 5};
  s.origin = {-10.0f, 20.0f, 30.5f};
  test::writeText(dir / "origin.mrc", mrcBytes(s));
  auto im = readMap(dir / "origin.mrc");
  ASSERT_TRUE(im);
  EXPECT_TRUE(im->worldPoint(0, 0, 0).isApprox(Vec3(-10, 20, 30.5)));
  EXPECT_TRUE(im->worldPoint(1, 2, 3).isApprox(Vec3(-10 + 1.5, 20 + 3, 30.5 + 4.5)));
}

TEST(Mrc, NonOrthogonalCellsSkewTheAxes) {
  const auto dir = test::scratchDir("mrc-skew");
  MrcSpec s;
  s.angles = {90, 120, 90};  // beta: c leans away from a
  test::writeText(dir / "skew.mrc", mrcBytes(s));
  auto im = readMap(dir / "skew.mrc");
  ASSERT_TRUE(im);
  const Vec3 c = im->direction.col(2);
  EXPECT_NEAR(c.dot(Vec3::UnitX()), std::cos(120 * M_PI / 180), 1e-9);
  EXPECT_NEAR(c.norm(), 1.0, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
}

TEST(Mrc, ExtendedHeaderIsSkipped) {
  const auto dir = test::scratchDir("mrc-ext");
  MrcSpec s;
  s.extended = 320;
  std::string bytes = mrcBytes(s);
  for (int i = 0; i < 320; ++i) bytes[1024 + i] = char(0x7f);  // garbage that must not be read as voxels
  test::writeText(dir / "ext.mrc", bytes);
  auto im = readMap(dir / "ext.mrc");
  ASSERT_TRUE(im);
  EXPECT_EQ(im->at(0, 0, 0), 0.0f);
  EXPECT_EQ(im->at(2, 3, 4), valueAt(2, 3, 4));
}

TEST(Mrc, HeaderStatisticsGiveTheRecommendedLevel) {
  const auto dir = test::scratchDir("mrc-level");
  MrcSpec s;
  s.mean = 2.0f;
  s.rms = 4.0f;
  test::writeText(dir / "level.mrc", mrcBytes(s));
  auto im = readMap(dir / "level.mrc");
  ASSERT_TRUE(im && im->recommendedLevel);
  EXPECT_DOUBLE_EQ(*im->recommendedLevel, 2.0 + 1.5 * 4.0);
  // Without statistics they are computed from the data.
  s.rms = 0;
  test::writeText(dir / "nostats.mrc", mrcBytes(s));
  std::vector<std::string> warnings;
  auto computed = readMap(dir / "nostats.mrc", &warnings);
  ASSERT_TRUE(computed && computed->recommendedLevel);
  double sum = 0, sum2 = 0;
  for (float v : computed->voxels) {
    sum += v;
    sum2 += v * v;
  }
  const double n = double(computed->voxels.size()), mean = sum / n;
  EXPECT_NEAR(*computed->recommendedLevel, mean + 1.5 * std::sqrt(sum2 / n - mean * mean), 1e-6);
  EXPECT_FALSE(warnings.empty());
}

TEST(Mrc, BadFilesAreRefusedWithTheReason) {
  const auto dir = test::scratchDir("mrc-bad");
  const std::string good = mrcBytes(MrcSpec{});
  auto refuse = [&](const std::string& name, const std::string& bytes, const std::string& reason) {
    const auto path = dir / name;
    test::writeText(path, bytes);
    const std::string err = errorReading(path);
    EXPECT_NE(err.find(path.string()), std::string::npos) << err;
    EXPECT_NE(err.find(reason), std::string::npos) << name << ": " << err;
  };
  refuse("short.mrc", good.substr(0, 600), "too short");
  refuse("truncated.mrc", good.substr(0, good.size() - 7), "truncated");
  refuse("empty.mrc", "", "too short");
  std::string garbage(2048, 'x');
  refuse("garbage.mrc", garbage, "not an MRC");
  MrcSpec s;
  s.mode = 4;
  refuse("complex.mrc", mrcBytes(s), "complex");
  s = MrcSpec{};
  s.axes = {1, 1, 3};
  refuse("axes.mrc", mrcBytes(s), "permutation");
  refuse("extended.mrc", std::string(good).replace(92, 4, std::string("\x00\x00\x00\x40", 4)), "extended header");
  std::string huge = good;
  test::Bytes b;
  b.at<std::int32_t>(0, 2000).at<std::int32_t>(4, 2000).at<std::int32_t>(8, 2000);
  huge.replace(0, 12, b.data);
  refuse("huge.mrc", huge, "truncated");
  std::string negative = good;
  negative.replace(4, 4, std::string("\xff\xff\xff\xff", 4));
  refuse("negative.mrc", negative, "not positive");
}

TEST(Mrc, RealMapsReadWithTheirHeaderCornerCases) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  // EMD-3001: a 160-byte extended header (NSYMBT), axis order Z, X, Y, a monoclinic cell.
  auto map = readMap(data / "volume/EMD-3001.map");
  ASSERT_TRUE(map);
  EXPECT_EQ(map->dims, (std::array<int, 3>{73, 43, 25}));
  EXPECT_NEAR(map->spacing[0], 33.03 / 72, 1e-4);  // columns run along Z
  EXPECT_NEAR(map->spacing[1], 17.93 / 40, 1e-4);  // rows along X
  EXPECT_NEAR(map->spacing[2], 4.71 / 12, 1e-4);   // sections along Y
  EXPECT_NEAR(map->direction.col(0).dot(Vec3::UnitX()), std::cos(94.326 * M_PI / 180), 1e-4);
  EXPECT_TRUE(map->direction.col(1).isApprox(Vec3::UnitX()));
  // Starts 0, -21, -12 (column, row, section).
  EXPECT_TRUE(map->worldPoint(0, 0, 0).isApprox(Vec3(-21 * 17.93 / 40, -12 * 4.71 / 12, 0), 1e-5));
  // The first voxel is the first float after the 1024 + 160 header bytes.
  const std::string raw = test::readText(data / "volume/EMD-3001.map");
  float first, later;
  std::memcpy(&first, raw.data() + 1184, 4);
  std::memcpy(&later, raw.data() + 1184 + 4 * (5 + 73 * (7 + 43 * 11)), 4);
  EXPECT_EQ(map->at(0, 0, 0), first);
  EXPECT_EQ(map->at(5, 7, 11), later);

  auto small = readMap(data / "volume/EMD-3197.map");
  ASSERT_TRUE(small && small->recommendedLevel);
  EXPECT_NEAR(small->spacing[0], 11.4, 1e-5);
  EXPECT_NEAR(*small->recommendedLevel, 0.78361201 + 1.5 * 2.39995289, 1e-5);
  EXPECT_TRUE(small->worldPoint(0, 0, 0).isApprox(Vec3(-2 * 11.4, 0, 0)));
}
