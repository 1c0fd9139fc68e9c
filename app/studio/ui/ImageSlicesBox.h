#pragma once
// The slices of the current image (in the information area): whether they are shown and a
// slider per axis for where each cuts. Hidden when the current model is not an image.

#include "document/Model.h"
#include "viewport/ViewOptions.h"

#include <QGroupBox>

#include <array>
#include <memory>

class QLabel;
class QSlider;

namespace bimesh {
struct ImageVolume;
}

namespace bimesh::studio {

class ImageSlicesBox : public QGroupBox {
  Q_OBJECT
public:
  explicit ImageSlicesBox(QWidget* parent = nullptr);
  // The image and where it is sliced now; a null image hides the box.
  void setImage(ModelId id, std::shared_ptr<const ImageVolume> image, const ImageSlices& slices);
  ModelId model() const { return id_; }
  ImageSlices slices() const;
  QSlider* slider(int axis) const { return sliders_[std::size_t(axis)]; }

signals:
  void slicesChanged(bimesh::studio::ModelId image, const bimesh::studio::ImageSlices& slices);

private:
  void updateLabels();
  ModelId id_ = 0;
  std::shared_ptr<const ImageVolume> image_;
  std::array<QSlider*, 3> sliders_{};
  std::array<QLabel*, 3> labels_{};
};

}  // namespace bimesh::studio
