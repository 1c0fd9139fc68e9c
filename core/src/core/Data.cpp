#include <bimesh/core/Data.h>
#include <bimesh/image/ImageVolume.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/molecule/Molecule.h>

#include <cstdio>

namespace bimesh {

const char* toString(DataKind kind) {
  switch (kind) {
    case DataKind::None: return "none";
    case DataKind::Surface: return "surface";
    case DataKind::TetMesh: return "tetmesh";
    case DataKind::Image: return "image";
    case DataKind::Molecule: return "molecule";
    case DataKind::Selection: return "selection";
  }
  return "none";
}

std::string describeKinds(DataKinds set) {
  std::string out;
  const DataKind all[] = {DataKind::Surface, DataKind::TetMesh, DataKind::Image, DataKind::Molecule,
                          DataKind::Selection};
  for (DataKind k : all) {
    if (!accepts(set, k)) continue;
    if (!out.empty()) out += " or ";
    out += toString(k);
  }
  return out.empty() ? "nothing" : out;
}

DataKind Data::kind() const {
  switch (value_.index()) {
    case 1: return std::get<1>(value_) ? DataKind::Surface : DataKind::None;
    case 2: return std::get<2>(value_) ? DataKind::TetMesh : DataKind::None;
    case 3: return std::get<3>(value_) ? DataKind::Image : DataKind::None;
    case 4: return std::get<4>(value_) ? DataKind::Molecule : DataKind::None;
    case 5: return std::get<5>(value_) ? DataKind::Selection : DataKind::None;
    default: return DataKind::None;
  }
}

BoundingBox Data::bounds() const {
  switch (kind()) {
    case DataKind::Surface: return get<SurfaceMesh>()->bounds();
    case DataKind::TetMesh: return get<TetMesh>()->bounds();
    case DataKind::Image: return get<ImageVolume>()->bounds();
    case DataKind::Molecule: return get<Molecule>()->bounds();
    default: return {};
  }
}

std::string Data::summary() const {
  char buf[160];
  switch (kind()) {
    case DataKind::Surface: {
      auto m = get<SurfaceMesh>();
      std::snprintf(buf, sizeof buf, "surface: %zu vertices, %zu triangles", m->n_vertices(),
                    m->n_faces());
      return buf;
    }
    case DataKind::TetMesh: {
      auto m = get<TetMesh>();
      std::snprintf(buf, sizeof buf, "tet mesh: %zu vertices, %zu tets, %zu marked faces",
                    m->points.size(), m->tets.size(), m->faces.size());
      return buf;
    }
    case DataKind::Image: {
      auto im = get<ImageVolume>();
      std::snprintf(buf, sizeof buf, "image: %d x %d x %d voxels, spacing %g x %g x %g%s%s",
                    im->dims[0], im->dims[1], im->dims[2], im->spacing.x(), im->spacing.y(),
                    im->spacing.z(), im->unit.empty() ? "" : " ", im->unit.c_str());
      return buf;
    }
    case DataKind::Molecule:
      std::snprintf(buf, sizeof buf, "molecule: %zu atoms", get<Molecule>()->atoms.size());
      return buf;
    case DataKind::Selection:
      std::snprintf(buf, sizeof buf, "selection: %zu faces", get<FaceSelection>()->faces.size());
      return buf;
    case DataKind::None: break;
  }
  return "empty";
}

const void* Data::identity() const {
  return std::visit(
      [](const auto& p) -> const void* {
        if constexpr (std::is_same_v<std::decay_t<decltype(p)>, std::monostate>) {
          return nullptr;
        } else {
          return p.get();
        }
      },
      value_);
}

BoundingBox ImageVolume::bounds() const {
  BoundingBox b;
  if (voxelCount() == 0) return b;
  for (int c = 0; c < 8; ++c) {
    b.extend(worldPoint((c & 1) ? dims[0] - 1 : 0, (c & 2) ? dims[1] - 1 : 0,
                        (c & 4) ? dims[2] - 1 : 0));
  }
  return b;
}

BoundingBox Molecule::bounds() const {
  BoundingBox b;
  for (const Atom& a : atoms) b.extend(a.position);
  return b;
}

}  // namespace bimesh
