#pragma once
// The three orthogonal slices of an image in the 3D view: a textured quad per axis, grey levels
// from SliceImages. Included only by the viewport's sources.

#include "viewport/SliceImages.h"
#include "viewport/ViewOptions.h"

#include <memory>

namespace Qt3DCore {
class QEntity;
}

namespace bimesh {
struct ImageVolume;
}

namespace bimesh::studio {

class SceneMaterials;

class SliceView {
public:
  SliceView(Qt3DCore::QEntity* root, SceneMaterials& materials);
  ~SliceView();
  // Redraws what changed: every slice for new data, else only those that moved.
  void update(std::shared_ptr<const ImageVolume> image, const ImageSlices& slices, bool visible);

private:
  struct Quad;
  std::unique_ptr<Quad> quads_[3];
  std::shared_ptr<const ImageVolume> image_;
  GreyWindow window_;
  ImageSlices shown_;
};

}  // namespace bimesh::studio
