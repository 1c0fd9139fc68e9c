#pragma once
// Between vtkImageData and ImageVolume, for the readers and writers that go through VTK, and
// collection of VTK's error messages (VTK would print them; we throw them as InputError).

#include "io/ImageFormats.h"

#include <vtkCallbackCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <string>

namespace bimesh::io {

class VtkErrors {
public:
  VtkErrors();
  // Collects the error events of `object`, and its warnings too when `warningsAreErrors`
  // (readers that only warn about data that does not match its declaration).
  void watch(vtkObject* object, bool warningsAreErrors = false);
  const std::string& text() const { return errors_; }
  bool any() const { return !errors_.empty(); }

private:
  static void onEvent(vtkObject*, unsigned long event, void* client, void* data);
  std::string errors_;
  vtkNew<vtkCallbackCommand> callback_;
};

// The scalars of a single-component image as an ImageVolume: dims, spacing, origin and the
// image's direction matrix. Fails naming the file for empty or multi-component images.
ImageRead imageFromVtk(vtkImageData* data, const std::string& file);
// A vtkImageData over the voxels of `image` (float, no copy: the image must outlive it), with
// the image's spacing, origin and direction.
vtkSmartPointer<vtkImageData> vtkViewOf(const ImageVolume& image);

}  // namespace bimesh::io
