#pragma once
// Readers and writers of 3D images (the mesh formats are in Formats.h). Readers fill an
// ImageVolume in physical coordinates and throw InputError naming the file and the problem;
// sizes in headers are checked against the file before anything is allocated.

#include "io/IoUtil.h"

#include <bimesh/image/ImageVolume.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh::io {

struct ImageRead {
  ImageVolume image;
  std::vector<std::string> warnings;
};

// MRC2014 / CCP4 maps (.mrc .map .ccp4): modes 0, 1, 2, 6 and 12, any axis order, either byte order.
ImageRead readMrc(const std::filesystem::path& path);
void writeMrc(const std::filesystem::path& path, const ImageVolume& image);

// NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through VTK; orientation from the sform, else the qform.
ImageRead readNifti(const std::filesystem::path& path);
void writeNifti(const std::filesystem::path& path, const ImageVolume& image);

// MetaImage (.mha with the data inline, .mhd with a detached data file), raw or zlib-compressed.
ImageRead readMetaImage(const std::filesystem::path& path);
void writeMetaImage(const std::filesystem::path& path, const ImageVolume& image);

// VTK XML image data (.vti) through VTK, and legacy STRUCTURED_POINTS .vtk files.
ImageRead readVtkImageXml(const std::filesystem::path& path);
void writeVtkImageXml(const std::filesystem::path& path, const ImageVolume& image);
bool isVtkLegacyImage(std::string_view bytes);
ImageRead readVtkLegacyImage(std::string_view bytes, const std::string& file);

// TIFF: one multi-page file, or single-page slices in name order (a folder of slices).
ImageRead readTiff(const std::filesystem::path& path);
ImageRead readTiffSlices(const std::vector<std::filesystem::path>& slices, const std::string& name);

// DICOM: one file (an enhanced multi-frame image, or a single slice), or a series of slices.
ImageRead readDicom(const std::filesystem::path& path);
ImageRead readDicomSeries(const std::vector<std::filesystem::path>& files, const std::string& name);

// A folder of DICOM files or of TIFF slices.
ImageRead readImageFolder(const std::filesystem::path& folder, std::string& formatName);

// The sample types of image files and their conversion to the float voxels of ImageVolume.
enum class SampleType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float16, Float32, Float64 };
std::size_t sampleSize(SampleType type);
const char* sampleName(SampleType type);
bool isIntegerSample(SampleType type);
// Converts `count` samples; `swapBytes` when the file's byte order is not the machine's.
void convertSamples(const char* src, std::size_t count, SampleType type, bool swapBytes, float* dst);

// Voxel count of dims, failing naming the file when a size is not positive or the count absurd.
std::size_t checkedVoxelCount(const std::array<std::int64_t, 3>& dims, const std::string& file);
// world = linear * index + translation: spacing from the column lengths, direction the rest.
void setAffine(ImageVolume& image, const Eigen::Matrix3d& linear, const Vec3& translation, const std::string& file);
// Integer images with few distinct values are segmentations: marks them as label images.
void detectLabels(ImageVolume& image, SampleType type);
// Whether the image's values are all integers in the range of `type` (for writers).
bool fitsInteger(const ImageVolume& image, double lo, double hi);

}  // namespace bimesh::io
