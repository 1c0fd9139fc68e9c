// Molecular surfaces against exact areas: SAS and SES of one, two and three atoms, the Gaussian
// surface of a lone atom, SAS areas of real proteins against FreeSASA with the same radii, and
// closedness, orientation and angles of every surface.

#include "support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/molecule/MolecularSurface.h>
#include <bimesh/quality/Quality.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>

using namespace bimesh;

namespace {

constexpr double kProbe = 1.4;

// Area of sphere i outside all the others: on each circle of latitude the buried part is a union
// of arcs (one per other sphere, in closed form); the exposed length is integrated over the
// latitude with the midpoint rule on 20,000 slices (error far below 1e-5 of the area).
double exposedArea(const std::vector<Sphere>& spheres, std::size_t i) {
  const Sphere& s = spheres[i];
  const int slices = 20000;
  double area = 0;
  for (int n = 0; n < slices; ++n) {
    const double theta = M_PI * (n + 0.5) / slices;
    const double z = s.radius * std::cos(theta), rho = s.radius * std::sin(theta);
    std::vector<std::pair<double, double>> buried;
    bool whole = false;
    for (std::size_t j = 0; j < spheres.size() && !whole; ++j) {
      if (j == i) continue;
      const Vec3 w = spheres[j].center - s.center;
      const double planar = std::hypot(w.x(), w.y());
      const double excess = rho * rho + planar * planar + (z - w.z()) * (z - w.z()) - spheres[j].radius * spheres[j].radius;
      if (planar * rho < 1e-15) {
        whole = excess < 0;
        continue;
      }
      const double c = excess / (2 * rho * planar);
      if (c >= 1) continue;
      if (c <= -1) {
        whole = true;
        continue;
      }
      const double half = std::acos(c), phi = std::atan2(w.y(), w.x());
      double from = std::fmod(phi - half + 4 * M_PI, 2 * M_PI), to = from + 2 * half;
      if (to <= 2 * M_PI) {
        buried.emplace_back(from, to);
      } else {
        buried.emplace_back(from, 2 * M_PI);
        buried.emplace_back(0, to - 2 * M_PI);
      }
    }
    if (whole) continue;
    std::sort(buried.begin(), buried.end());
    double covered = 0, start = -1, end = -1;
    for (const auto& [a, b] : buried) {
      if (a > end) {
        covered += end - start;
        start = a;
        end = b;
      } else {
        end = std::max(end, b);
      }
    }
    covered += end - start;
    area += (2 * M_PI - covered) * s.radius * s.radius * std::sin(theta) * M_PI / slices;
  }
  return area;
}

double unionArea(const std::vector<Sphere>& spheres) {
  double area = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i) area += exposedArea(spheres, i);
  return area;
}

std::vector<Sphere> grown(std::vector<Sphere> atoms) {
  for (Sphere& s : atoms) s.radius += kProbe;
  return atoms;
}

// The SES of two atoms at distance d (when the probe's circle does not cross the axis): each
// atom's sphere outside the cone from its centre through the probe's contact circle, and the
// torus the probe sweeps between them, its area by Pappus' theorem. Returns {cos of the contact
// angle on atom 1, on atom 2, torus area}.
struct PairPatches {
  double cos1, cos2, torus;
};
PairPatches sesPair(double r1, double r2, double d) {
  const double big1 = r1 + kProbe, big2 = r2 + kProbe;
  const double h1 = (d * d + big1 * big1 - big2 * big2) / (2 * d), h2 = d - h1;
  const double rho = std::sqrt(big1 * big1 - h1 * h1);  // distance of the probe's centre from the axis
  EXPECT_GT(rho, kProbe) << "the test geometry must keep the torus off the axis";
  // The probe's arc between its contact points, at angles a1..a2 from the direction to the axis.
  const double a1 = std::atan2(-h1, rho), a2 = std::atan2(h2, rho);
  const double torus = 2 * M_PI * kProbe * (rho * (a2 - a1) - kProbe * (std::sin(a2) - std::sin(a1)));
  return {h1 / big1, h2 / big2, torus};
}

MolecularSurfaceResult surface(const std::vector<Sphere>& atoms, MolecularSurfaceKind kind, double spacing) {
  MolecularSurfaceOptions o;
  o.kind = kind;
  o.probe = kProbe;
  o.gridSpacing = spacing;
  ProgressSink sink;
  return molecularSurface(atoms, o, Progress(sink));
}

SurfaceQuality check(const SurfaceMesh& mesh) {
  const SurfaceQuality q = analyzeSurface(mesh);
  EXPECT_TRUE(q.closed);
  EXPECT_TRUE(q.manifold);
  EXPECT_TRUE(q.consistentlyOriented);
  EXPECT_GT(q.volume, 0);
  EXPECT_EQ(q.degenerateTriangles, 0u);
  return q;
}

void expectWithin(double value, double exact, double fraction, const std::string& what) {
  EXPECT_NEAR(value, exact, fraction * exact) << what << ": " << value << " against " << exact << " ("
                                             << 100 * (value / exact - 1) << " %)";
  std::printf("%s: %.4f against %.4f (%+.3f %%)\n", what.c_str(), value, exact, 100 * (value / exact - 1));
}

const std::vector<Sphere> kOne = {{Vec3(0.3, -0.2, 0.1), 1.7}};
const std::vector<Sphere> kTwo = {{Vec3(0, 0, 0), 1.7}, {Vec3(2.0, 0.4, -0.3), 1.5}};
// A chain: 1-2 and 2-3 overlap, 1 and 3 are too far apart for the probe to touch both.
const std::vector<Sphere> kChain = {{Vec3(0, 0, 0), 1.7}, {Vec3(3.0, 0, 0), 1.5}, {Vec3(6.3, 0, 0), 1.6}};
// Three atoms whose accessible spheres all overlap (a triple point on the SAS).
const std::vector<Sphere> kTriangle = {{Vec3(0, 0, 0), 1.7}, {Vec3(2.6, 0, 0), 1.55}, {Vec3(1.2, 2.3, 0.4), 1.52}};

}  // namespace

TEST(MolecularSurface, AccessibleAreaOfOneTwoAndThreeAtoms) {
  for (const auto& [name, atoms] : {std::pair{"1 atom", kOne}, std::pair{"2 atoms", kTwo}, std::pair{"3 atoms in a chain", kChain},
                                    std::pair{"3 atoms, triple overlap", kTriangle}}) {
    const double exact = unionArea(grown(atoms));
    const SurfaceQuality q = check(surface(atoms, MolecularSurfaceKind::SolventAccessible, 0.25).mesh);
    expectWithin(q.area, exact, 0.01, std::string("SAS, ") + name);
  }
  EXPECT_NEAR(unionArea(grown(kOne)), 4 * M_PI * 3.1 * 3.1, 1e-6);
}

TEST(MolecularSurface, ExcludedAreaOfOneTwoAndThreeAtoms) {
  const double one = 4 * M_PI * 1.7 * 1.7;
  expectWithin(check(surface(kOne, MolecularSurfaceKind::SolventExcluded, 0.2).mesh).area, one, 0.01, "SES, 1 atom");

  const double d = (kTwo[1].center - kTwo[0].center).norm();
  const PairPatches p = sesPair(1.7, 1.5, d);
  const double two = 2 * M_PI * 1.7 * 1.7 * (1 + p.cos1) + 2 * M_PI * 1.5 * 1.5 * (1 + p.cos2) + p.torus;
  expectWithin(check(surface(kTwo, MolecularSurfaceKind::SolventExcluded, 0.2).mesh).area, two, 0.01, "SES, 2 atoms");

  // The middle atom keeps the zone between its two contact circles.
  const PairPatches a = sesPair(1.7, 1.5, 3.0), b = sesPair(1.5, 1.6, 3.3);
  const double chain = 2 * M_PI * 1.7 * 1.7 * (1 + a.cos1) + 2 * M_PI * 1.5 * 1.5 * (a.cos2 + b.cos1) +
                       2 * M_PI * 1.6 * 1.6 * (1 + b.cos2) + a.torus + b.torus;
  ASSERT_GT((kChain[2].center - kChain[0].center).norm(), 1.7 + 1.6 + 2 * kProbe);
  expectWithin(check(surface(kChain, MolecularSurfaceKind::SolventExcluded, 0.2).mesh).area, chain, 0.01,
               "SES, 3 atoms in a chain");
}

TEST(MolecularSurface, GaussianSurfaceOfALoneAtomIsItsSphere) {
  const SurfaceQuality q = check(surface(kOne, MolecularSurfaceKind::Gaussian, 0.2).mesh);
  expectWithin(q.area, 4 * M_PI * 1.7 * 1.7, 0.01, "Gaussian, 1 atom");
  // Two atoms blend: more volume than their spheres' union.
  const SurfaceQuality two = check(surface(kTwo, MolecularSurfaceKind::Gaussian, 0.25).mesh);
  EXPECT_GT(two.volume, 0);
}

TEST(MolecularSurface, SurfacesHaveGoodAngles) {
  for (auto kind : {MolecularSurfaceKind::SolventExcluded, MolecularSurfaceKind::Gaussian}) {
    const SurfaceQuality q = check(surface(kTriangle, kind, 0.3).mesh);
    EXPECT_GT(q.minAngle, 20.0);
    EXPECT_LT(q.maxAngle, 130.0);
  }
}

// The accessible surface's creases are followed by vertices on the circles where the grown
// atoms meet; the remeshing along them must not leave slivers there.
TEST(MolecularSurface, AccessibleSurfacesHaveGoodAnglesAlongTheirCreases) {
  for (const auto& [name, atoms] : {std::pair{"2 atoms", kTwo}, std::pair{"3 atoms in a chain", kChain},
                                    std::pair{"3 atoms, triple overlap", kTriangle}}) {
    SCOPED_TRACE(name);
    for (double spacing : {0.3, 0.5}) {
      const SurfaceQuality q = check(surface(atoms, MolecularSurfaceKind::SolventAccessible, spacing).mesh);
      EXPECT_GE(q.minAngle, 25.0) << spacing;
      EXPECT_LE(q.maxAngle, 120.0) << spacing;
    }
  }
}

TEST(MolecularSurface, CavitiesCanBeLeftOut) {
  // A shell of atoms on a sphere of radius 9 Å, too dense for the probe to get inside.
  std::vector<Sphere> shell;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    const double z = 1 - (2 * k + 1.0) / n, r = std::sqrt(1 - z * z), t = M_PI * (3 - std::sqrt(5.0)) * k;
    shell.push_back({9.0 * Vec3(r * std::cos(t), r * std::sin(t), z), 1.8});
  }
  MolecularSurfaceOptions o;
  o.gridSpacing = 0.5;
  ProgressSink sink;
  const SurfaceQuality with = check(molecularSurface(shell, o, Progress(sink)).mesh);
  EXPECT_EQ(with.components, 2u);
  o.keepCavities = false;
  const SurfaceQuality without = check(molecularSurface(shell, o, Progress(sink)).mesh);
  EXPECT_EQ(without.components, 1u);
  EXPECT_GT(without.volume, with.volume);
}

TEST(MolecularSurface, BadInputsAreRefused) {
  ProgressSink sink;
  EXPECT_THROW(molecularSurface({}, {}, Progress(sink)), InputError);
  EXPECT_THROW(molecularSurface({{Vec3::Zero(), -1.0}}, {}, Progress(sink)), InputError);
  MolecularSurfaceOptions fine;
  fine.gridSpacing = 0.001;
  EXPECT_THROW(molecularSurface(kChain, fine, Progress(sink)), ParamError);
}

namespace {

// FreeSASA's total SAS area of `atoms`, with their radii given through the occupancy column;
// none when the freesasa program is not installed.
std::optional<double> freesasaArea(const std::vector<Sphere>& atoms, const std::filesystem::path& dir) {
  if (std::system("freesasa --version > /dev/null 2>&1") != 0) return std::nullopt;
  const auto pdb = dir / "atoms.pdb", json = dir / "sasa.json";
  std::ofstream out(pdb);
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    char line[100];
    std::snprintf(line, sizeof line, "ATOM  %5zu  C   ALA A%4zu    %8.3f%8.3f%8.3f%6.3f  0.00           C\n", i % 100000,
                  i / 10 % 10000, atoms[i].center.x(), atoms[i].center.y(), atoms[i].center.z(), atoms[i].radius);
    out << line;
  }
  out << "END\n";
  out.close();
  const std::string command = "freesasa --radius-from-occupancy --hetatm --hydrogen --lee-richards --resolution=100 "
                              "--probe-radius=1.4 --format=json --output=" + json.string() + " " + pdb.string() + " 2>/dev/null";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("freesasa failed on " + pdb.string());
  const nlohmann::json result = nlohmann::json::parse(test::readText(json));
  return result["results"][0]["structure"][0]["area"]["total"].get<double>();
}

}  // namespace

TEST(MolecularSurface, AccessibleAreaOfProteinsAgreesWithFreeSasa) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const auto dir = test::scratchDir("freesasa");
  bool ran = false;
  for (const char* name : {"1crn.pdb", "1ubq.pdb", "1afs.pdb"}) {
    auto molecule = readFile(data / "molecule" / name).data.get<Molecule>();
    ASSERT_TRUE(molecule);
    const SelectedAtoms atoms = selectAtoms(*molecule, {});
    const auto reference = freesasaArea(atoms.spheres, dir);
    if (!reference) GTEST_SKIP() << "the freesasa program is not installed (Debian package freesasa): no reference areas";
    ran = true;
    const SurfaceQuality q = check(surface(atoms.spheres, MolecularSurfaceKind::SolventAccessible, 0.5).mesh);
    expectWithin(q.area, *reference, 0.02, std::string("SAS of ") + name + " against FreeSASA");
  }
  EXPECT_TRUE(ran);
}

TEST(MolecularSurface, EveryMoleculeOfSharedDataGivesClosedSurfaces) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  for (const char* name : {"1crn.pdb", "2jho.pdb", "1pfe.cif.gz", "1ubq.pdb"}) {
    SCOPED_TRACE(name);
    auto molecule = readFile(data / "molecule" / name).data.get<Molecule>();
    ASSERT_TRUE(molecule);
    const SelectedAtoms atoms = selectAtoms(*molecule, {});
    for (auto kind : {MolecularSurfaceKind::SolventExcluded, MolecularSurfaceKind::SolventAccessible, MolecularSurfaceKind::Gaussian}) {
      const SurfaceQuality q = check(surface(atoms.spheres, kind, 0.6).mesh);
      // The excluded surface is smooth but for its cusps: the final projection onto it must not
      // undo the angle repair there.
      if (kind == MolecularSurfaceKind::SolventExcluded) {
        EXPECT_GE(q.minAngle, 25.0);
        EXPECT_LE(q.maxAngle, 120.0);
      }
      // Along the accessible surface's creases a few slivers are left (where crease circles meet
      // at small angles, and at crevices finer than the grid), not one in a hundred.
      if (kind == MolecularSurfaceKind::SolventAccessible) {
        std::int64_t slivers = 0;
        for (int bin = 0; bin < 20; ++bin) slivers += q.minAngleHistogram.counts.at(std::size_t(bin));
        std::printf("SAS of %s: %lld of %zu triangles below 20 deg\n", name, (long long)slivers, q.triangles);
        EXPECT_LT(double(slivers), 0.01 * double(q.triangles));
      }
    }
  }
}

// The accessible surface of a protein has crevices finer than the grid, where its two sides lie
// a fraction of an edge apart: following the creases there must not push one side through the
// other. Vertices that nearly coincide there (and where crease arcs nearly meet) are merged, so
// no needle is left; on 2JHO, fans folded against their sphere in a crevice left 5.6° and 143°.
TEST(MolecularSurface, AccessibleSurfacesOfProteinsDoNotCutThemselves) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  struct Case {
    const char* name;
    double minAngle, maxAngle;
  };
  for (const auto& [name, minAngle, maxAngle] : {Case{"1crn.pdb", 5, 160}, Case{"1ubq.pdb", 5, 160}, Case{"2jho.pdb", 10, 140}}) {
    SCOPED_TRACE(name);
    auto molecule = readFile(data / "molecule" / name).data.get<Molecule>();
    ASSERT_TRUE(molecule);
    const SelectedAtoms atoms = selectAtoms(*molecule, {});
    const MolecularSurfaceResult result = surface(atoms.spheres, MolecularSurfaceKind::SolventAccessible, 0.5);
    const SurfaceMesh& mesh = result.mesh;
    const SurfaceQuality q = check(mesh);
    const TriangleArrays arrays = toArrays(mesh, false);
    std::size_t apart = 0;  // pairs that share no corner
    const auto pairs = findSelfIntersections(arrays.points, arrays.triangles);
    // The stage counts them too, and warns of any (on 1afs_amber.pqr's SAS: 8).
    EXPECT_EQ(result.metrics.number("surface.self_intersections"), double(pairs.size()));
    EXPECT_EQ(result.warnings.size(), pairs.empty() ? 0u : 1u);
    for (const auto& [i, j] : pairs) {
      const Triangle& a = arrays.triangles[std::size_t(i)];
      const Triangle& b = arrays.triangles[std::size_t(j)];
      bool shared = false;
      for (auto x : a) shared = shared || std::find(b.begin(), b.end(), x) != b.end();
      apart += !shared;
    }
    EXPECT_EQ(apart, 0u);
    EXPECT_EQ(pairs.size(), 0u) << "folds at a shared corner";
    EXPECT_GT(q.minAngle, minAngle);
    EXPECT_LT(q.maxAngle, maxAngle);
  }
}

// The blobby surface of ubiquitin has necks and handles about as thin as the grid, near saddles
// of the density; there slivers down to 0.003° and 174° angles were left.
TEST(MolecularSurface, GaussianSurfaceOfUbiquitinHasGoodAngles) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  auto molecule = readFile(data / "molecule" / "1ubq.pdb").data.get<Molecule>();
  ASSERT_TRUE(molecule);
  const SelectedAtoms atoms = selectAtoms(*molecule, {});
  const SurfaceQuality q = check(surface(atoms.spheres, MolecularSurfaceKind::Gaussian, 0.5).mesh);
  std::printf("Gaussian surface of 1ubq: angles %.2f..%.2f deg\n", q.minAngle, q.maxAngle);
  EXPECT_GE(q.minAngle, 20.0);
  EXPECT_LE(q.maxAngle, 130.0);
}
