#include <bimesh/core/Error.h>
#include <bimesh/edit/Resample.h>
#include <bimesh/edit/SurfaceEditing.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModHausdorffT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalDeviationT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <algorithm>
#include <cmath>

namespace bimesh {
namespace {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;
using HH = SurfaceMesh::HalfedgeHandle;

constexpr double kDeg = 180.0 / M_PI;

double minAngleOf(const SurfaceMesh& m) {
  double lo = 180;
  for (FH f : m.faces()) {
    auto it = m.cfv_begin(f);
    const Vec3 a = m.position(*it), b = m.position(*++it), c = m.position(*++it);
    const auto t = triangleAngles(a, b, c);
    lo = std::min({lo, t[0], t[1], t[2]});
  }
  return m.n_faces() ? lo : 0.0;
}

bool coversAll(const SurfaceMesh& m, const std::vector<char>& region) {
  if (region.empty()) return true;
  for (FH f : m.faces())
    if (std::size_t(f.idx()) >= region.size() || !region[f.idx()]) return false;
  return true;
}

bool coversNone(const SurfaceMesh& m, const std::vector<char>& region) {
  for (FH f : m.faces())
    if (std::size_t(f.idx()) < region.size() && region[f.idx()]) return false;
  return true;
}

// Edge length wanted in a patch cut from a surface: the border's own length at the border,
// blending smoothly into the target over about two of the longer of both.
class BlendedSizing {
public:
  BlendedSizing(const SurfaceMesh& patch, double target) : target_(target) {
    for (const auto& loop : boundaryLoops(patch))
      for (HH h : loop) {
        const Vec3 a = patch.position(patch.from_vertex_handle(h)), b = patch.position(patch.to_vertex_handle(h));
        segments_.triangles.push_back({std::int32_t(segments_.points.size()), std::int32_t(segments_.points.size() + 1),
                                       std::int32_t(segments_.points.size() + 1)});
        segments_.points.push_back(a);
        segments_.points.push_back(b);
        length_.push_back((b - a).norm());
      }
    if (!segments_.triangles.empty()) tree_ = TriangleBvh(segments_.points, segments_.triangles);
  }
  double operator()(const Vec3& p) const {
    if (tree_.empty()) return target_;
    const TriangleBvh::ClosestHit hit = tree_.closest(p);
    const double border = length_[hit.triangle];
    double s = std::clamp(std::sqrt(hit.distanceSquared) / (2.0 * std::max(border, target_)), 0.0, 1.0);
    s = s * s * (3 - 2 * s);
    return border + (target_ - border) * s;
  }

private:
  double target_;
  TriangleArrays segments_;  // border edges as flat triangles (a, b, b)
  std::vector<double> length_;
  TriangleBvh tree_;
};

// Isotropic remeshing of the mesh (or of one region of it, its border fixed), projected onto the
// surface as it was, then angle repair.
SurfaceMesh remeshRegion(SurfaceMesh mesh, const std::vector<char>& region, double target, int iterations,
                         double minAngle, double maxAngle, double featureAngle, const Progress& progress) {
  IsotropicOptions iso;
  iso.targetEdge = target;
  iso.iterations = iterations;
  iso.featureAngle = featureAngle;
  AngleRepairOptions repair;
  repair.minAngle = minAngle;
  repair.maxAngle = maxAngle;
  repair.featureAngle = featureAngle;
  const Progress remeshing = progress.subRange(0.0, 0.7), repairing = progress.subRange(0.7, 1.0);
  if (coversAll(mesh, region)) {
    const TriangleArrays reference = toArrays(mesh, false);
    const TriangleBvh tree(reference.points, reference.triangles);
    const ShapeConstraint shape{&tree, 0, &reference};
    remeshIsotropic(mesh, iso, shape, &remeshing);
    if (minAngle > 0) repairAngles(mesh, repair, shape, &repairing);
    mesh.garbage_collection();
    return mesh;
  }
  SurfaceMesh patch = extractPatch(mesh, region);
  const TriangleArrays reference = toArrays(patch, false);
  const TriangleBvh tree(reference.points, reference.triangles);
  const ShapeConstraint shape{&tree, 0, &reference};
  const BlendedSizing sizing(patch, target);
  iso.keepBoundary = true;
  iso.sizing = [&sizing](const Vec3& p) { return sizing(p); };
  remeshIsotropic(patch, iso, shape, &remeshing);
  if (minAngle > 0) repairAngles(patch, repair, shape, &repairing);
  splitEdgesJoinedOutside(patch, mesh, region);
  std::size_t split = 0;
  SurfaceMesh result = replaceFaces(mesh, region, {&patch}, &split);
  if (split) throw StageFailure("internal error: the remeshed region does not fit back (" + std::to_string(split) + " vertices)");
  return result;
}

// Refuses collapses that would make an angle smaller than the bound, unless the faces around
// already had a smaller one (then no new angle may be smaller than that).
template <class MeshT>
class ModMinAngleT : public OpenMesh::Decimater::ModBaseT<MeshT> {
public:
  DECIMATING_MODULE(ModMinAngleT, MeshT, MinAngle);
  explicit ModMinAngleT(MeshT& mesh) : Base(mesh, true), mesh_(Base::mesh()) {}
  void setMinAngle(double degrees) { bound_ = degrees; }

  float collapse_priority(const CollapseInfo& ci) override {
    double before = 180, after = 180;
    for (FH f : mesh_.vf_range(ci.v0)) {
      std::array<Vec3, 3> p;
      int k = 0, moved = -1;
      for (VH v : mesh_.fv_range(f)) {
        if (v == ci.v0) moved = k;
        p[k++] = mesh_.position(v);
      }
      before = std::min(before, smallest(p));
      if (f == ci.fl || f == ci.fr) continue;
      p[moved] = SurfaceMesh::toVec(ci.p1);
      after = std::min(after, smallest(p));
    }
    return after >= std::min(bound_, before) ? float(Base::LEGAL_COLLAPSE) : float(Base::ILLEGAL_COLLAPSE);
  }

private:
  static double smallest(const std::array<Vec3, 3>& p) {
    const auto t = triangleAngles(p[0], p[1], p[2]);
    return std::min({t[0], t[1], t[2]});
  }
  MeshT& mesh_;
  double bound_ = 20.0;
};

class DecimationObserver : public OpenMesh::Decimater::Observer {
public:
  DecimationObserver(const Progress& progress, std::size_t expected)
      : Observer(std::max<std::size_t>(1, expected / 200)), progress_(progress), expected_(std::max<std::size_t>(1, expected)) {}
  void notify(std::size_t step) override { progress_.report(std::min(1.0, double(step) / double(expected_)), "decimating"); }
  bool abort() const override { return progress_.cancelled(); }

private:
  const Progress progress_;  // a copy: callers pass sub-ranges made on the spot
  std::size_t expected_;
};

void markCreases(SurfaceMesh& m, double featureAngle) {
  if (featureAngle >= 180) return;
  const double cosAngle = std::cos(featureAngle / kDeg);
  m.update_face_normals();
  for (auto e : m.edges()) {
    if (m.is_boundary(e)) continue;
    const FH a = m.face_handle(m.halfedge_handle(e, 0)), b = m.face_handle(m.halfedge_handle(e, 1));
    if ((m.normal(a) | m.normal(b)) >= cosAngle) continue;
    m.status(e).set_feature(true);
    m.status(m.to_vertex_handle(m.halfedge_handle(e, 0))).set_feature(true);
    m.status(m.to_vertex_handle(m.halfedge_handle(e, 1))).set_feature(true);
  }
}

SurfaceMesh decimate(SurfaceMesh mesh, const CoarsenOptions& o, const TriangleArrays& input, const TriangleBvh& inputTree,
                     const Progress& progress) {
  const bool local = !coversAll(mesh, o.region);
  OpenMesh::FPropHandleT<bool> inRegion;
  mesh.add_property(inRegion);
  for (FH f : mesh.faces()) mesh.property(inRegion, f) = !local || o.region[f.idx()];
  if (local)
    for (VH v : mesh.vertices())
      for (FH f : mesh.vf_range(v))
        if (!mesh.property(inRegion, f)) mesh.status(v).set_locked(true);
  mesh.update_normals();
  markCreases(mesh, o.featureAngle);
  auto collapse = [&](SurfaceMesh& target, double angleBound) {
    using Decimater = OpenMesh::Decimater::DecimaterT<SurfaceMesh>;
    Decimater decimater(target);
    OpenMesh::Decimater::ModQuadricT<SurfaceMesh>::Handle quadric;
    decimater.add(quadric);
    decimater.module(quadric).unset_max_err();
    OpenMesh::Decimater::ModNormalDeviationT<SurfaceMesh>::Handle normals;
    decimater.add(normals);
    decimater.module(normals).set_normal_deviation(o.maxNormalDeviation);
    OpenMesh::Decimater::ModAspectRatioT<SurfaceMesh>::Handle aspect;
    decimater.add(aspect);
    decimater.module(aspect).set_aspect_ratio(float(o.maxAspectRatio));
    OpenMesh::Decimater::ModHausdorffT<SurfaceMesh>::Handle hausdorff;
    if (o.maxError > 0) {
      decimater.add(hausdorff);
      decimater.module(hausdorff).set_tolerance(o.maxError);
    }
    typename ModMinAngleT<SurfaceMesh>::Handle angles;
    if (angleBound > 0) {
      decimater.add(angles);
      decimater.module(angles).setMinAngle(angleBound);
    }
    if (!decimater.initialize()) throw StageFailure("internal error: the decimater did not start");
    const std::size_t faces = target.n_faces();
    DecimationObserver observer(progress.subRange(0.0, 0.8), o.targetFaces && o.targetFaces < faces ? (faces - o.targetFaces) / 2 : faces / 2);
    decimater.set_observer(&observer);
    if (o.targetFaces) decimater.decimate_to_faces(0, o.targetFaces);
    else decimater.decimate(0);
    decimater.set_observer(nullptr);
    progress.throwIfCancelled();
    target.garbage_collection();
  };
  // On a regular, anisotropic grid every first collapse makes an angle below the bound, so the
  // angle module can refuse them all; then it allows half the bound, and the repair below lifts
  // the angles.
  const bool mayRetry = o.minAngle > 0 && o.targetFaces > 0;
  const SurfaceMesh original = mayRetry ? mesh : SurfaceMesh();
  collapse(mesh, o.minAngle);
  if (mayRetry && mesh.n_faces() > o.targetFaces * 11 / 10) {
    mesh = original;
    collapse(mesh, 0.5 * o.minAngle);
  }
  mesh.garbage_collection();
  for (VH v : mesh.vertices()) mesh.status(v).set_locked(false);
  for (auto e : mesh.edges()) mesh.status(e).set_feature(false);
  for (VH v : mesh.vertices()) mesh.status(v).set_feature(false);
  if (o.minAngle <= 0) return mesh;

  // Lift the angles still below the bound, on the input's surface and within the error bound.
  AngleRepairOptions repair;
  repair.minAngle = o.minAngle;
  repair.maxAngle = std::max(120.0, 180.0 - 2.0 * o.minAngle);
  repair.featureAngle = o.featureAngle;
  const ShapeConstraint shape{&inputTree, o.maxError, &input};
  const Progress repairing = progress.subRange(0.8, 1.0);
  std::vector<char> region(mesh.n_faces(), 0);
  for (FH f : mesh.faces()) region[f.idx()] = mesh.property(inRegion, f);
  mesh.remove_property(inRegion);
  if (!local) {
    repairAngles(mesh, repair, shape, &repairing);
    mesh.garbage_collection();
    return mesh;
  }
  SurfaceMesh patch = extractPatch(mesh, region);
  repairAngles(patch, repair, shape, &repairing);
  splitEdgesJoinedOutside(patch, mesh, region);
  return replaceFaces(mesh, region, {&patch});
}

void checkRegion(const SurfaceMesh& m, const std::vector<char>& region) {
  if (!region.empty() && coversNone(m, region)) throw InputError("the face selection is empty");
  // Work on a selection is not ready: remeshed regions can cross the faces around them.
  if (!coversAll(m, region))
    throw ParamError("refining or coarsening a face selection is not available yet; select the whole surface");
}

}  // namespace

SurfaceMesh refineSurface(const SurfaceMesh& input, const RefineOptions& o, const Progress& progress, ResampleReport* report) {
  ResampleReport local;
  ResampleReport& rep = report ? *report : local;
  SurfaceMesh mesh = withoutInputRecords(input);
  checkRegion(mesh, o.region);
  rep.facesBefore = mesh.n_faces();
  rep.minAngleBefore = minAngleOf(mesh);
  if (o.method == RefineOptions::Method::Loop) {
    if (!coversAll(mesh, o.region))
      throw ParamError("Loop subdivision works on the whole surface; use method=isotropic to refine a selection");
    OpenMesh::Subdivider::Uniform::LoopT<SurfaceMesh, double> loop;
    loop.attach(mesh);
    for (int level = 0; level < o.levels; ++level) {
      progress.throwIfCancelled();
      progress.report(std::size_t(level), std::size_t(o.levels), "Loop subdivision");
      loop(1);
    }
    loop.detach();
    mesh.garbage_collection();
  } else {
    if (!(o.targetEdge > 0)) throw ParamError("target_edge must be above 0 for isotropic refinement");
    mesh = remeshRegion(std::move(mesh), o.region, o.targetEdge, o.iterations, o.minAngle, o.maxAngle, o.featureAngle, progress);
  }
  rep.facesAfter = mesh.n_faces();
  rep.minAngleAfter = minAngleOf(mesh);
  return mesh;
}

SurfaceMesh coarsenSurface(const SurfaceMesh& input, const CoarsenOptions& o, const Progress& progress, ResampleReport* report) {
  ResampleReport local;
  ResampleReport& rep = report ? *report : local;
  SurfaceMesh mesh = withoutInputRecords(input);
  checkRegion(mesh, o.region);
  rep.facesBefore = mesh.n_faces();
  rep.minAngleBefore = minAngleOf(mesh);
  if (o.targetFaces >= mesh.n_faces()) {
    rep.log.push_back("the surface has " + std::to_string(mesh.n_faces()) + " faces, not more than the " +
                      std::to_string(o.targetFaces) + " asked for: left as it is");
    rep.facesAfter = rep.facesBefore;
    rep.minAngleAfter = rep.minAngleBefore;
    return mesh;
  }
  if (o.method == CoarsenOptions::Method::Isotropic) {
    double target = o.targetEdge;
    if (o.targetFaces) {
      // Faces of the region wanted, and the edge length that gives them (equilateral triangles).
      double area = 0;
      std::size_t outside = 0;
      for (FH f : mesh.faces()) {
        if (o.region.empty() || o.region[f.idx()]) area += mesh.calc_face_area(f);
        else ++outside;
      }
      if (o.targetFaces <= outside)
        throw ParamError("target_faces " + std::to_string(o.targetFaces) + " is not above the " + std::to_string(outside) +
                         " faces outside the selection");
      target = std::sqrt(4.0 * area / (std::sqrt(3.0) * double(o.targetFaces - outside)));
    }
    if (!(target > 0)) throw ParamError("isotropic coarsening needs target_faces or target_edge");
    mesh = remeshRegion(std::move(mesh), o.region, target, 6, o.minAngle, std::max(120.0, 180.0 - 2.0 * o.minAngle),
                        o.featureAngle, progress);
  } else {
    const TriangleArrays reference = toArrays(mesh, false);
    const TriangleBvh tree(reference.points, reference.triangles);
    mesh = decimate(std::move(mesh), o, reference, tree, progress);
    if (o.targetFaces && mesh.n_faces() > o.targetFaces * 11 / 10)
      rep.log.push_back("stopped at " + std::to_string(mesh.n_faces()) + " faces: further collapses would break the "
                        "error, normal, aspect or angle bounds");
  }
  rep.facesAfter = mesh.n_faces();
  rep.minAngleAfter = minAngleOf(mesh);
  return mesh;
}

}  // namespace bimesh
