#pragma once
// Data: an immutable, shared handle to one piece of document data (a surface, a tet mesh, an
// image, a molecule or a face selection). Stages read Data and return new Data; undo in the GUI
// swaps handles, so no data is ever copied or recomputed to undo a step.

#include <bimesh/core/Geometry.h>

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace bimesh {

class SurfaceMesh;
struct TetMesh;
struct ImageVolume;
struct Molecule;

// A set of faces of a surface mesh, by face index (e.g. picked in the GUI).
struct FaceSelection {
  std::vector<std::int32_t> faces;
};

enum class DataKind : std::uint8_t {
  None = 0,
  Surface = 1,
  TetMesh = 2,
  Image = 4,
  Molecule = 8,
  Selection = 16,
};
using DataKinds = std::uint8_t;  // a bit set of DataKind
constexpr DataKinds kinds(DataKind k) { return static_cast<DataKinds>(k); }
constexpr DataKinds operator|(DataKind a, DataKind b) { return kinds(a) | kinds(b); }
constexpr bool accepts(DataKinds set, DataKind k) { return (set & kinds(k)) != 0; }

const char* toString(DataKind kind);         // "surface", "tetmesh", ...
std::string describeKinds(DataKinds kinds);  // "surface or tetmesh"

class Data {
public:
  Data() = default;
  Data(std::shared_ptr<const SurfaceMesh> mesh) : value_(std::move(mesh)) {}
  Data(std::shared_ptr<const TetMesh> mesh) : value_(std::move(mesh)) {}
  Data(std::shared_ptr<const ImageVolume> image) : value_(std::move(image)) {}
  Data(std::shared_ptr<const Molecule> molecule) : value_(std::move(molecule)) {}
  Data(std::shared_ptr<const FaceSelection> selection) : value_(std::move(selection)) {}

  DataKind kind() const;
  bool empty() const { return kind() == DataKind::None; }
  explicit operator bool() const { return !empty(); }

  // The held object, or null when the data is of another kind.
  template <class T>
  std::shared_ptr<const T> get() const {
    if (auto p = std::get_if<std::shared_ptr<const T>>(&value_)) return *p;
    return nullptr;
  }

  BoundingBox bounds() const;
  // One line for logs and information panels, e.g. "surface: 4980 vertices, 9956 triangles".
  std::string summary() const;
  // Identity of the held object (two handles to the same object compare equal).
  const void* identity() const;

private:
  std::variant<std::monostate, std::shared_ptr<const SurfaceMesh>, std::shared_ptr<const TetMesh>,
               std::shared_ptr<const ImageVolume>, std::shared_ptr<const Molecule>,
               std::shared_ptr<const FaceSelection>>
      value_;
};

}  // namespace bimesh
