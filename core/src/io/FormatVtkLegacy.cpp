// VTK legacy .vtk files: POLYDATA and UNSTRUCTURED_GRID, ASCII and binary (big endian), with the
// classic cell lists and the 5.1 OFFSETS/CONNECTIVITY layout. Cell data arrays named like a
// marker (marker, region, gmsh:physical, medit:ref, CellEntityIds...) become markers/regions.

#include "io/Formats.h"

#include "util/Text.h"

#include <algorithm>

namespace bimesh::io {
namespace {

enum class VtkType { UInt8, Int8, UInt16, Int16, UInt32, Int32, UInt64, Int64, Float32, Float64, Bit };

bool parseVtkType(std::string_view name, VtkType& t) {
  const std::string n = util::lower(name);
  static const std::pair<const char*, VtkType> kNames[] = {
      {"unsigned_char", VtkType::UInt8},   {"char", VtkType::Int8},          {"unsigned_short", VtkType::UInt16},
      {"short", VtkType::Int16},           {"unsigned_int", VtkType::UInt32}, {"int", VtkType::Int32},
      {"unsigned_long", VtkType::UInt64},  {"long", VtkType::Int64},          {"vtktypeuint64", VtkType::UInt64},
      {"vtktypeint64", VtkType::Int64},    {"vtkidtype", VtkType::Int64},     {"float", VtkType::Float32},
      {"double", VtkType::Float64},        {"bit", VtkType::Bit},             {"vtktypeint32", VtkType::Int32},
      {"vtktypeuint32", VtkType::UInt32}};
  for (const auto& [s, type] : kNames)
    if (n == s) {
      t = type;
      return true;
    }
  return false;
}

std::size_t sizeOf(VtkType t) {
  switch (t) {
    case VtkType::UInt8: case VtkType::Int8: case VtkType::Bit: return 1;
    case VtkType::UInt16: case VtkType::Int16: return 2;
    case VtkType::UInt32: case VtkType::Int32: case VtkType::Float32: return 4;
    case VtkType::UInt64: case VtkType::Int64: case VtkType::Float64: return 8;
  }
  return 1;
}

const char* kMarkerNames[] = {"marker", "region", "gmsh:physical", "medit:ref", "CellEntityIds", "tetgen:ref",
                              "boundary_marker", "MaterialIds", "material"};

int markerRank(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kMarkerNames); ++i)
    if (util::iequals(name, kMarkerNames[i])) return int(i);
  return -1;
}

class LegacyReader {
public:
  LegacyReader(std::string_view bytes, const std::string& file) : bytes_(bytes), s_(bytes, file), file_(file) {}

  MeshArrays read() {
    const std::string_view first = s_.restOfLine();
    if (!util::startsWith(first, "# vtk DataFile Version")) s_.fail("not a VTK legacy file: the first line must be '# vtk DataFile Version x.y'");
    double version = 0;
    util::parseDouble(util::trim(first.substr(22)), version);
    s_.restOfLine();  // title
    const std::string_view enc = s_.restOfLine();
    if (util::iequals(enc, "BINARY")) binary_ = true;
    else if (!util::iequals(enc, "ASCII")) s_.fail("the third line must be ASCII or BINARY, found '" + std::string(enc.substr(0, 20)) + "'");
    if (s_.token() != "DATASET") s_.fail("expected 'DATASET'");
    const std::string dataset = util::lower(s_.token());
    if (dataset == "polydata") polydata_ = true;
    else if (dataset != "unstructured_grid")
      s_.fail("DATASET " + dataset + " holds no surface or tetrahedra (only POLYDATA and UNSTRUCTURED_GRID are meshes)");
    s_.skipLine();

    std::vector<std::int32_t> cellTypes;
    Cells cells;
    while (!s_.atEnd()) {
      const std::string kw = util::lower(s_.token());
      if (kw == "points") {
        const std::size_t n = s_.count("the point count", binary_ ? 12 : 6);
        VtkType t = type();
        s_.skipLine();
        std::vector<double> v = values(t, 3 * n);
        m_.points.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
          m_.points[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
          checkFinite(m_.points[i], i, file_);
        }
      } else if (kw == "vertices" || kw == "lines" || kw == "polygons" || kw == "triangle_strips" || kw == "cells") {
        Cells c = cellList();
        if (kw == "cells") {
          cells = std::move(c);
        } else {
          const int kind = kw == "polygons" ? 7 : kw == "triangle_strips" ? 6 : kw == "lines" ? 4 : 1;
          for (std::size_t i = 0; i + 1 < c.offsets.size(); ++i) {
            polyCells_.offsets.push_back(std::int64_t(polyCells_.ids.size()));
            polyCells_.ids.insert(polyCells_.ids.end(), c.ids.begin() + c.offsets[i], c.ids.begin() + c.offsets[i + 1]);
            polyTypes_.push_back(kind);
          }
        }
      } else if (kw == "cell_types") {
        const std::size_t n = s_.count("the cell type count", binary_ ? 4 : 2);
        s_.skipLine();
        std::vector<double> v = values(VtkType::Int32, n);
        cellTypes.assign(v.begin(), v.end());
      } else if (kw == "cell_data" || kw == "point_data") {
        const std::size_t n = s_.count("the data count", 0);
        s_.skipLine();
        attributes(kw == "cell_data", n);
      } else if (kw == "field") {
        s_.token();
        const std::size_t arrays = s_.count("the field array count", 0);
        s_.skipLine();
        for (std::size_t a = 0; a < arrays; ++a) fieldArray(false, 0);
      } else if (kw == "metadata") {
        metadata();
      } else {
        s_.fail("unknown keyword '" + kw.substr(0, 30) + "'");
      }
    }
    if (polydata_) {
      polyCells_.offsets.push_back(std::int64_t(polyCells_.ids.size()));
      build(polyCells_, polyTypes_);
    } else {
      if (cells.offsets.size() > 1 && cellTypes.size() + 1 != cells.offsets.size())
        failInput(file_, std::to_string(cells.offsets.size() - 1) + " cells but " + std::to_string(cellTypes.size()) + " cell types");
      build(cells, cellTypes);
    }
    applyMarkers();
    if (skipped_) m_.warnings.push_back(std::to_string(skipped_) + " cells that are neither triangles nor tetrahedra were skipped");
    if (polygons_) m_.warnings.push_back(std::to_string(polygons_) + " polygons and strips were split into triangles");
    return std::move(m_);
  }

private:
  struct Cells {
    std::vector<std::int64_t> offsets{0};
    std::vector<std::int64_t> ids;
  };
  // Where each cell went, so cell data can follow it.
  struct Target {
    char kind;  // 0 none, 't' triangles, 'T' tet
    std::int64_t first, count;
  };

  VtkType type() {
    VtkType t;
    const std::string_view name = s_.token();
    if (!parseVtkType(name, t)) s_.fail("unknown data type '" + std::string(name.substr(0, 30)) + "'");
    return t;
  }

  std::vector<double> values(VtkType t, std::size_t n) {
    std::vector<double> out(n);
    if (!binary_) {
      for (std::size_t i = 0; i < n; ++i) out[i] = s_.real();
      return out;
    }
    BinaryReader r(bytes_, file_, s_.offset(), true);
    if (t == VtkType::Bit) {
      r.skip((n + 7) / 8, "bit values");
    } else {
      r.need(n * sizeOf(t), "binary values");
      for (std::size_t i = 0; i < n; ++i) {
        switch (t) {
          case VtkType::UInt8: out[i] = r.read<std::uint8_t>("values"); break;
          case VtkType::Int8: out[i] = r.read<std::int8_t>("values"); break;
          case VtkType::UInt16: out[i] = r.read<std::uint16_t>("values"); break;
          case VtkType::Int16: out[i] = r.read<std::int16_t>("values"); break;
          case VtkType::UInt32: out[i] = r.read<std::uint32_t>("values"); break;
          case VtkType::Int32: out[i] = r.read<std::int32_t>("values"); break;
          case VtkType::UInt64: out[i] = double(r.read<std::uint64_t>("values")); break;
          case VtkType::Int64: out[i] = double(r.read<std::int64_t>("values")); break;
          case VtkType::Float32: out[i] = r.read<float>("values"); break;
          case VtkType::Float64: out[i] = r.read<double>("values"); break;
          case VtkType::Bit: break;
        }
      }
    }
    s_.seek(r.offset());
    return out;
  }

  Cells cellList() {
    const std::size_t n = s_.count("the cell count", binary_ ? 4 : 2);
    const std::size_t size = s_.count("the cell list size", binary_ ? 4 : 2);
    s_.skipLine();
    Cells c;
    if (s_.peek() == "OFFSETS") {  // 5.1 layout: n is the offset count, size the connectivity size
      s_.token();
      VtkType t = type();
      s_.skipLine();
      std::vector<double> off = values(t, n);
      s_.expect("CONNECTIVITY");
      t = type();
      s_.skipLine();
      std::vector<double> conn = values(t, size);
      c.offsets.assign(off.begin(), off.end());
      if (c.offsets.empty()) c.offsets.push_back(0);
      c.ids.assign(conn.begin(), conn.end());
      for (std::size_t i = 0; i + 1 < c.offsets.size(); ++i)
        if (c.offsets[i] < 0 || c.offsets[i] > c.offsets[i + 1] || std::size_t(c.offsets[i + 1]) > c.ids.size())
          failInput(file_, "the cell offsets are not increasing or exceed the connectivity");
      return c;
    }
    std::vector<double> raw = values(VtkType::Int32, size);
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (k >= raw.size()) failInput(file_, "the cell list is shorter than its " + std::to_string(n) + " cells need");
      const std::int64_t count = std::int64_t(raw[k++]);
      if (count < 0 || k + std::size_t(count) > raw.size())
        failInput(file_, "cell " + std::to_string(i) + " claims " + std::to_string(count) + " points, past the end of the cell list");
      c.ids.insert(c.ids.end(), raw.begin() + k, raw.begin() + k + count);
      k += std::size_t(count);
      c.offsets.push_back(std::int64_t(c.ids.size()));
    }
    return c;
  }

  void build(const Cells& c, const std::vector<std::int32_t>& types) {
    const std::int64_t np = std::int64_t(m_.points.size());
    std::vector<std::int32_t> poly;
    for (std::size_t i = 0; i + 1 < c.offsets.size(); ++i) {
      const std::int64_t a = c.offsets[i], b = c.offsets[i + 1];
      for (std::int64_t k = a; k < b; ++k)
        if (c.ids[k] < 0 || c.ids[k] >= np)
          failInput(file_, "cell " + std::to_string(i) + " refers to point " + std::to_string(c.ids[k]) + ", but there are " +
                               std::to_string(np) + " points");
      const int type = i < types.size() ? types[i] : 0;
      const std::int64_t n = b - a;
      Target target{0, 0, 0};
      if ((type == 10 && n == 4) || (type == 24 && n == 10)) {
        target = {'T', std::int64_t(m_.tets.size()), 1};
        m_.tets.push_back({std::int32_t(c.ids[a]), std::int32_t(c.ids[a + 1]), std::int32_t(c.ids[a + 2]),
                           std::int32_t(c.ids[a + 3])});
      } else if ((type == 5 && n == 3) || (type == 22 && n == 6)) {
        target = {'t', std::int64_t(m_.triangles.size()), 1};
        m_.triangles.push_back({std::int32_t(c.ids[a]), std::int32_t(c.ids[a + 1]), std::int32_t(c.ids[a + 2])});
      } else if ((type == 7 || type == 9) && n >= 3) {
        poly.assign(c.ids.begin() + a, c.ids.begin() + b);
        target = {'t', std::int64_t(m_.triangles.size()), n - 2};
        fanTriangulate(poly, m_.triangles);
        if (n > 3) ++polygons_;
      } else if (type == 6 && n >= 3) {
        target = {'t', std::int64_t(m_.triangles.size()), n - 2};
        for (std::int64_t k = a; k + 2 < b; ++k) {
          const bool even = (k - a) % 2 == 0;
          const std::int32_t p = std::int32_t(c.ids[k]), q = std::int32_t(c.ids[k + 1]), r = std::int32_t(c.ids[k + 2]);
          if (p == q || q == r || p == r) continue;  // strips use repeated points to restart
          m_.triangles.push_back(even ? Triangle{p, q, r} : Triangle{q, p, r});
        }
        target.count = std::int64_t(m_.triangles.size()) - target.first;
        ++polygons_;
      } else if (polydata_ && (type == 1 || type == 4)) {
        // vertices and lines of a polydata carry no surface
      } else {
        ++skipped_;
      }
      targets_.push_back(target);
    }
  }

  void attributes(bool cellData, std::size_t n) {
    while (!s_.atEnd()) {
      const std::string kw = util::lower(s_.peek());
      if (kw == "scalars") {
        s_.token();
        const std::string name(s_.token());
        VtkType t = type();
        std::size_t comps = 1;
        if (s_.moreOnLine()) comps = std::size_t(s_.integer(1, 4, "the scalar component count"));
        s_.skipLine();
        if (util::lower(s_.peek()) == "lookup_table") s_.skipLine();
        std::vector<double> v = values(t, n * comps);
        if (cellData && comps == 1) offerMarkers(name, std::move(v));
      } else if (kw == "color_scalars") {
        s_.token();
        s_.token();
        const std::size_t k = std::size_t(s_.integer(1, 4, "the colour component count"));
        s_.skipLine();
        values(binary_ ? VtkType::UInt8 : VtkType::Float32, n * k);
      } else if (kw == "lookup_table") {
        s_.token();
        s_.token();
        const std::size_t size = s_.count("the lookup table size", binary_ ? 4 : 8);
        s_.skipLine();
        values(binary_ ? VtkType::UInt8 : VtkType::Float32, 4 * size);
      } else if (kw == "vectors" || kw == "normals") {
        s_.token();
        s_.token();
        VtkType t = type();
        s_.skipLine();
        values(t, 3 * n);
      } else if (kw == "texture_coordinates") {
        s_.token();
        s_.token();
        const std::size_t dim = std::size_t(s_.integer(1, 3, "the texture dimension"));
        VtkType t = type();
        s_.skipLine();
        values(t, dim * n);
      } else if (kw == "tensors" || kw == "tensors6") {
        s_.token();
        s_.token();
        VtkType t = type();
        s_.skipLine();
        values(t, (kw == "tensors" ? 9 : 6) * n);
      } else if (kw == "global_ids" || kw == "pedigree_ids") {
        s_.token();
        s_.token();
        VtkType t = type();
        s_.skipLine();
        values(t, n);
      } else if (kw == "field") {
        s_.token();
        s_.token();
        const std::size_t arrays = s_.count("the field array count", 0);
        s_.skipLine();
        for (std::size_t a = 0; a < arrays; ++a) fieldArray(cellData, n);
      } else if (kw == "metadata") {
        s_.token();
        metadata();
      } else {
        return;  // the next section
      }
    }
  }

  void fieldArray(bool cellData, std::size_t n) {
    const std::string name(s_.token());
    if (name == "NULL_ARRAY") {
      s_.skipLine();
      return;
    }
    const std::size_t comps = s_.count("the component count", 0);
    const std::size_t tuples = s_.count("the tuple count", binary_ ? 1 : 2);
    VtkType t = type();
    s_.skipLine();
    if (comps > 64 || tuples * comps > bytes_.size()) failInput(file_, "field array '" + name + "' is larger than the file");
    std::vector<double> v = values(t, comps * tuples);
    if (cellData && comps == 1 && tuples == n) offerMarkers(name, std::move(v));
    if (util::lower(s_.peek()) == "metadata") {
      s_.token();
      metadata();
    }
  }

  void metadata() {
    // Ends with an empty line.
    s_.skipLine();
    while (!s_.atEnd()) {
      const std::size_t before = s_.offset();
      const std::string_view line = s_.restOfLine();
      if (line.empty() || s_.offset() == before) break;
    }
  }

  void offerMarkers(const std::string& name, std::vector<double> v) {
    const int rank = markerRank(name);
    if (rank < 0 || (markerRank_ >= 0 && rank >= markerRank_)) return;
    markerRank_ = rank;
    cellMarkers_ = std::move(v);
  }

  void applyMarkers() {
    if (markerRank_ < 0) return;
    if (cellMarkers_.size() != targets_.size()) {
      m_.warnings.push_back("the cell data '" + std::string(kMarkerNames[markerRank_]) + "' does not match the cells and was ignored");
      return;
    }
    m_.triangleMarkers.assign(m_.triangles.size(), 0);
    m_.tetRegions.assign(m_.tets.size(), 0);
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      const Target& t = targets_[i];
      for (std::int64_t k = 0; k < t.count; ++k) {
        if (t.kind == 't') m_.triangleMarkers[t.first + k] = std::int32_t(cellMarkers_[i]);
        if (t.kind == 'T') m_.tetRegions[t.first + k] = std::int32_t(cellMarkers_[i]);
      }
    }
    if (m_.tets.empty()) m_.tetRegions.clear();
    if (m_.triangles.empty()) m_.triangleMarkers.clear();
  }

  std::string_view bytes_;
  TextScanner s_;
  std::string file_;
  bool binary_ = false, polydata_ = false;
  MeshArrays m_;
  Cells polyCells_{{}, {}};
  std::vector<std::int32_t> polyTypes_;
  std::vector<Target> targets_;
  std::vector<double> cellMarkers_;
  int markerRank_ = -1;
  std::size_t skipped_ = 0, polygons_ = 0;
};

}  // namespace

MeshArrays readVtkLegacy(std::string_view bytes, const std::string& file) { return LegacyReader(bytes, file).read(); }

std::string writeVtkLegacy(const MeshArrays& m, bool binary) {
  ByteWriter w(true);
  const bool surface = m.tets.empty();
  w.text("# vtk DataFile Version 4.2\nwritten by bimesh\n");
  w.text(binary ? "BINARY\n" : "ASCII\n");
  w.text(surface ? "DATASET POLYDATA\n" : "DATASET UNSTRUCTURED_GRID\n");
  w.text("POINTS ");
  w.number(m.points.size());
  w.text(" double\n");
  for (const Vec3& p : m.points) {
    for (int c = 0; c < 3; ++c) {
      if (binary) {
        w.put(p[c]);
      } else {
        if (c) w.text(" ");
        w.number(p[c]);
      }
    }
    if (!binary) w.text("\n");
  }
  if (binary) w.text("\n");
  auto putInt = [&](std::int64_t v, bool last) {
    if (binary) {
      w.put(std::int32_t(v));
    } else {
      w.number(v);
      w.text(last ? "\n" : " ");
    }
  };
  const std::size_t cells = m.tets.size() + m.triangles.size();
  w.text(surface ? "POLYGONS " : "CELLS ");
  w.number(cells);
  w.text(" ");
  w.number(4 * m.triangles.size() + 5 * m.tets.size());
  w.text("\n");
  for (const Tet& t : m.tets) {
    putInt(4, false);
    for (int k = 0; k < 4; ++k) putInt(t[k], k == 3);
  }
  for (const Triangle& t : m.triangles) {
    putInt(3, false);
    for (int k = 0; k < 3; ++k) putInt(t[k], k == 2);
  }
  if (binary) w.text("\n");
  if (!surface) {
    w.text("CELL_TYPES ");
    w.number(cells);
    w.text("\n");
    for (std::size_t i = 0; i < m.tets.size(); ++i) putInt(10, true);
    for (std::size_t i = 0; i < m.triangles.size(); ++i) putInt(5, true);
    if (binary) w.text("\n");
  }
  const bool markers = !m.tetRegions.empty() || !m.triangleMarkers.empty();
  if (markers) {
    w.text("CELL_DATA ");
    w.number(cells);
    w.text("\nSCALARS marker int 1\nLOOKUP_TABLE default\n");
    for (std::size_t i = 0; i < m.tets.size(); ++i) putInt(m.tetRegions.empty() ? 1 : m.tetRegions[i], true);
    for (std::size_t i = 0; i < m.triangles.size(); ++i) putInt(m.triangleMarkers.empty() ? 1 : m.triangleMarkers[i], true);
    if (binary) w.text("\n");
  }
  return std::move(w.out);
}

}  // namespace bimesh::io
