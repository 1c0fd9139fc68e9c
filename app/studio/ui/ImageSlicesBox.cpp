#include "ui/ImageSlicesBox.h"

#include "viewport/SliceImages.h"

#include <bimesh/image/ImageVolume.h>

#include <QFontMetrics>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>

namespace bimesh::studio {

ImageSlicesBox::ImageSlicesBox(QWidget* parent) : QGroupBox(tr("Slices"), parent) {
  setObjectName(QStringLiteral("imageSlices"));
  setCheckable(true);
  setChecked(true);
  setToolTip(tr("Three orthogonal slices through the image, in grey levels from its 1st percentile "
                "(black) to the header's contour level or its 99th percentile (white)"));
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(6, 2, 6, 2);
  grid->setVerticalSpacing(0);
  const char* names[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a) {
    auto* name = new QLabel(QLatin1String(names[a]), this);
    auto* slider = new QSlider(Qt::Horizontal, this);
    slider->setObjectName(QStringLiteral("slice") + QLatin1String(names[a]));
    slider->setToolTip(tr("Where the slice across the %1 axis cuts (voxel index)").arg(QLatin1String(names[a])));
    slider->setMinimumWidth(72);
    auto* label = new QLabel(this);
    label->setMinimumWidth(QFontMetrics(label->font()).horizontalAdvance(QStringLiteral("000 / 000")));
    label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    grid->addWidget(name, a, 0);
    grid->addWidget(slider, a, 1);
    grid->addWidget(label, a, 2);
    sliders_[std::size_t(a)] = slider;
    labels_[std::size_t(a)] = label;
    connect(slider, &QSlider::valueChanged, this, [this] {
      updateLabels();
      if (image_) emit slicesChanged(id_, slices());
    });
  }
  grid->setColumnStretch(1, 1);
  connect(this, &QGroupBox::toggled, this, [this] {
    if (image_) emit slicesChanged(id_, slices());
  });
  setVisible(false);
}

void ImageSlicesBox::setImage(ModelId id, std::shared_ptr<const ImageVolume> image, const ImageSlices& slices) {
  id_ = image ? id : 0;
  image_ = std::move(image);
  setVisible(image_ != nullptr);
  if (!image_) return;
  const ImageSlices s = resolvedSlices(*image_, slices);
  for (int a = 0; a < 3; ++a) {
    QSlider* slider = sliders_[std::size_t(a)];
    const QSignalBlocker block(slider);
    slider->setRange(0, std::max(0, image_->dims[std::size_t(a)] - 1));
    slider->setValue(s.index[std::size_t(a)]);
  }
  {
    const QSignalBlocker block(this);
    setChecked(s.visible);
  }
  updateLabels();
}

ImageSlices ImageSlicesBox::slices() const {
  ImageSlices s;
  for (int a = 0; a < 3; ++a) s.index[std::size_t(a)] = sliders_[std::size_t(a)]->value();
  s.visible = isChecked();
  return s;
}

void ImageSlicesBox::updateLabels() {
  for (int a = 0; a < 3; ++a)
    labels_[std::size_t(a)]->setText(QStringLiteral("%1 / %2").arg(sliders_[std::size_t(a)]->value()).arg(sliders_[std::size_t(a)]->maximum()));
}

}  // namespace bimesh::studio
