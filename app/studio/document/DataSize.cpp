#include "document/DataSize.h"

#include <bimesh/image/ImageVolume.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/molecule/Molecule.h>

namespace bimesh::studio {

qint64 approximateBytes(const Data& data) {
  switch (data.kind()) {
    case DataKind::Surface: {
      auto m = data.get<SurfaceMesh>();
      // OpenMesh: point, normal, status and halfedge per vertex; halfedge, normal and status per
      // face; next, prev, vertex and face per halfedge, about 3 halfedges per face.
      return qint64(m->n_vertices()) * 56 + qint64(m->n_faces()) * 32 + qint64(m->n_halfedges()) * 16 +
             qint64(m->n_edges()) * 4;
    }
    case DataKind::TetMesh: {
      auto m = data.get<TetMesh>();
      return qint64(m->points.size()) * 24 + qint64(m->tets.size()) * 16 + qint64(m->regions.size()) * 4 +
             qint64(m->faces.size()) * 12 + qint64(m->faceMarkers.size()) * 4;
    }
    case DataKind::Image: return qint64(data.get<ImageVolume>()->voxels.size()) * 4;
    case DataKind::Molecule: return qint64(data.get<Molecule>()->atoms.size()) * qint64(sizeof(Atom) + 16);
    case DataKind::Selection: return qint64(data.get<FaceSelection>()->faces.size()) * 4;
    case DataKind::None: return 0;
  }
  return 0;
}

}  // namespace bimesh::studio
