// TIFF stacks through VTK's reader: a multi-page file, or single-page slices (a folder of them,
// in name order). TIFF has no voxel size in 3D, so the spacing is 1 (the resolution tags, when
// present at all, are a print resolution); row 0 of each page is j = 0.

#include "io/VtkImageBridge.h"

#include <vtkStringArray.h>
#include <vtkTIFFReader.h>
#include <vtk_tiff.h>

#include <algorithm>
#include <fstream>

namespace bimesh::io {
namespace {

// Walks the file's chain of image directories (IFDs) and checks that every directory and every
// strip or tile of pixels lies inside the file: libtiff would otherwise read a truncated stack
// as a shorter one. Returns the number of pages.
std::size_t checkTiffPages(const std::filesystem::path& path, const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) failInput(file, "is a folder, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) failInput(file, "no such file");
  std::ifstream in(path, std::ios::binary);
  auto bytesAt = [&](std::uint64_t offset, std::size_t n, const char* what) {
    if (offset > size || n > size - offset) failInput(file, std::string("is truncated: the ") + what + " lies beyond the end of the file");
    std::string b(n, '\0');
    in.seekg(std::streamoff(offset));
    in.read(b.data(), std::streamsize(n));
    return b;
  };
  const std::string h = bytesAt(0, 8, "header");
  const bool little = h[0] == 'I' && h[1] == 'I', big = h[0] == 'M' && h[1] == 'M';
  auto number = [&](const std::string& b, std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int k = 0; k < n; ++k) {
      const auto byte = std::uint64_t(static_cast<unsigned char>(b[at + (big ? k : n - 1 - k)]));
      v = (v << 8) | byte;
    }
    return v;
  };
  if (!little && !big) failInput(file, "not a TIFF file (no II*/MM* signature)");
  const std::uint64_t magic = number(h, 2, 2);
  if (magic != 42 && magic != 43) failInput(file, "not a TIFF file (no II*/MM* signature)");
  const bool bigTiff = magic == 43;
  const int offsetSize = bigTiff ? 8 : 4, countSize = bigTiff ? 8 : 2, entrySize = bigTiff ? 20 : 12;
  std::uint64_t ifd = bigTiff ? number(bytesAt(8, 8, "header"), 0, 8) : number(h, 4, 4);
  std::size_t pages = 0;
  std::vector<std::uint64_t> seen;
  while (ifd != 0) {
    if (std::find(seen.begin(), seen.end(), ifd) != seen.end()) failInput(file, "its image directories form a loop (corrupt file)");
    seen.push_back(ifd);
    if (++pages > 1000000) failInput(file, "has more image directories than any real stack (corrupt file)");
    const std::uint64_t entries = number(bytesAt(ifd, std::size_t(countSize), "image directory"), 0, countSize);
    if (entries > 100000) failInput(file, "has an image directory with " + std::to_string(entries) + " entries (corrupt file)");
    const std::string dir = bytesAt(ifd + std::uint64_t(countSize), std::size_t(entries * entrySize + offsetSize), "image directory");
    std::vector<std::uint64_t> offsets, counts;
    for (std::uint64_t e = 0; e < entries; ++e) {
      const std::size_t at = std::size_t(e * entrySize);
      const auto tag = number(dir, at, 2), type = number(dir, at + 2, 2);
      const std::uint64_t n = number(dir, at + 4, bigTiff ? 8 : 4);
      if (tag != 273 && tag != 279 && tag != 324 && tag != 325) continue;
      const int width = type == 3 ? 2 : type == 4 ? 4 : type == 16 ? 8 : 0;
      if (width == 0 || n == 0 || n > 100000000) failInput(file, "has a strip table of an unexpected type or size");
      const std::size_t valueAt = at + 4 + std::size_t(bigTiff ? 8 : 4);
      const std::string values = n * width <= std::uint64_t(offsetSize)
                                     ? dir.substr(valueAt, std::size_t(offsetSize))
                                     : bytesAt(number(dir, valueAt, offsetSize), std::size_t(n * width), "strip table");
      auto& list = (tag == 273 || tag == 324) ? offsets : counts;
      for (std::uint64_t k = 0; k < n; ++k) list.push_back(number(values, std::size_t(k * width), width));
    }
    if (offsets.empty() || offsets.size() != counts.size())
      failInput(file, "page " + std::to_string(pages) + " has no valid table of where its pixels are");
    for (std::size_t k = 0; k < offsets.size(); ++k)
      if (offsets[k] > size || counts[k] > size - offsets[k])
        failInput(file, "is truncated: the pixels of page " + std::to_string(pages) + " run past the end of the file");
    ifd = number(dir, std::size_t(entries * entrySize), offsetSize);
  }
  if (pages == 0) failInput(file, "holds no image");
  return pages;
}

ImageRead readWith(vtkTIFFReader* reader, const std::string& name) {
  VtkErrors errors;
  errors.watch(reader);
  reader->SetOrientationType(ORIENTATION_TOPLEFT);
  reader->IgnoreColorMapOn();  // palette images are label images: keep the indices
  reader->SpacingSpecifiedFlagOn();
  reader->SetDataSpacing(1, 1, 1);
  reader->Update();
  if (errors.any() || reader->GetErrorCode() != 0 || !reader->GetOutput())
    failInput(name, "VTK could not read the TIFF data" + (errors.any() ? ": " + errors.text() : std::string()));
  ImageRead out = imageFromVtk(reader->GetOutput(), name);
  out.image.spacing = Vec3::Ones();
  out.image.origin = Vec3::Zero();
  out.image.direction.setIdentity();
  out.warnings.push_back("TIFF stores no voxel size: the spacing is 1 and coordinates are in voxels");
  return out;
}

}  // namespace

ImageRead readTiff(const std::filesystem::path& path) {
  const std::string file = displayName(path);
  const std::size_t pages = checkTiffPages(path, file);
  vtkNew<vtkTIFFReader> reader;
  reader->SetFileName(path.c_str());
  ImageRead out = readWith(reader, file);
  if (std::size_t(out.image.dims[2]) != pages)
    failInput(file, "has " + std::to_string(pages) + " pages but " + std::to_string(out.image.dims[2]) +
                        " could be read (pages of different sizes or types?)");
  return out;
}

ImageRead readTiffSlices(const std::vector<std::filesystem::path>& slices, const std::string& name) {
  if (slices.empty()) failInput(name, "holds no TIFF slices");
  vtkNew<vtkStringArray> names;
  for (const auto& s : slices) {
    checkTiffPages(s, displayName(s));
    names->InsertNextValue(s.string());
  }
  vtkNew<vtkTIFFReader> reader;
  reader->SetFileNames(names);
  ImageRead out = readWith(reader, name);
  if (out.image.dims[2] != int(slices.size()))
    failInput(name, "the " + std::to_string(slices.size()) + " TIFF slices gave " + std::to_string(out.image.dims[2]) +
                        " image planes (are some of them multi-page files or of different sizes?)");
  return out;
}

}  // namespace bimesh::io
