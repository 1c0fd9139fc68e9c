// PLY (Stanford polygon format): ASCII, binary little and big endian.

#include "io/Formats.h"

#include "util/Text.h"

#include <array>

namespace bimesh::io {
namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parseType(std::string_view name, PlyType& t) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, type] : kNames)
    if (name == n) {
      t = type;
      return true;
    }
  return false;
}

std::size_t sizeOf(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

struct Property {
  std::string name;
  PlyType type = PlyType::Float32;
  bool isList = false;
  PlyType countType = PlyType::UInt8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> props;
};

double readBinary(BinaryReader& r, PlyType t) {
  switch (t) {
    case PlyType::Int8: return r.read<std::int8_t>("a PLY value");
    case PlyType::UInt8: return r.read<std::uint8_t>("a PLY value");
    case PlyType::Int16: return r.read<std::int16_t>("a PLY value");
    case PlyType::UInt16: return r.read<std::uint16_t>("a PLY value");
    case PlyType::Int32: return r.read<std::int32_t>("a PLY value");
    case PlyType::UInt32: return r.read<std::uint32_t>("a PLY value");
    case PlyType::Float32: return r.read<float>("a PLY value");
    case PlyType::Float64: return r.read<double>("a PLY value");
  }
  return 0;
}

bool isIndexList(const Property& p) {
  return p.isList && (p.name == "vertex_indices" || p.name == "vertex_index");
}

}  // namespace

MeshArrays readPly(std::string_view bytes, const std::string& file) {
  // --- header ---
  TextScanner h(bytes, file);
  if (h.token() != "ply") h.fail("not a PLY file: it does not start with 'ply'");
  h.skipLine();
  enum class Encoding { Ascii, Little, Big } enc = Encoding::Ascii;
  bool haveFormat = false;
  std::vector<Element> elements;
  while (true) {
    if (h.atEnd()) h.fail("the header has no end_header line");
    const std::string_view kw = h.token();
    if (kw == "format") {
      const std::string_view f = h.token();
      if (f == "ascii") enc = Encoding::Ascii;
      else if (f == "binary_little_endian") enc = Encoding::Little;
      else if (f == "binary_big_endian") enc = Encoding::Big;
      else h.fail("unknown PLY format '" + std::string(f) + "'");
      haveFormat = true;
      h.skipLine();
    } else if (kw == "comment" || kw == "obj_info") {
      h.skipLine();
    } else if (kw == "element") {
      Element e;
      e.name = std::string(h.token());
      const std::int64_t n = h.integer();
      if (n < 0 || std::uint64_t(n) > bytes.size()) h.fail("element '" + e.name + "' has an impossible count " + std::to_string(n));
      e.count = std::size_t(n);
      elements.push_back(std::move(e));
      h.skipLine();
    } else if (kw == "property") {
      if (elements.empty()) h.fail("a property comes before any element");
      Property p;
      std::string_view t = h.token();
      if (t == "list") {
        p.isList = true;
        if (!parseType(h.token(), p.countType)) h.fail("unknown list count type");
        t = h.token();
      }
      if (!parseType(t, p.type)) h.fail("unknown property type '" + std::string(t) + "'");
      p.name = std::string(h.token());
      elements.back().props.push_back(std::move(p));
      h.skipLine();
    } else if (kw == "end_header") {
      h.skipLine();
      break;
    } else {
      h.fail("unknown header line '" + std::string(kw) + "'");
    }
  }
  if (!haveFormat) h.fail("the header has no format line");

  MeshArrays m;
  const Element* vertexElement = nullptr;
  for (const Element& e : elements)
    if (e.name == "vertex") vertexElement = &e;
  if (!vertexElement) failInput(file, "the PLY file has no vertex element");
  int xyz[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < vertexElement->props.size(); ++i) {
    const auto& name = vertexElement->props[i].name;
    if (name == "x") xyz[0] = int(i);
    if (name == "y") xyz[1] = int(i);
    if (name == "z") xyz[2] = int(i);
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) failInput(file, "the vertex element has no x, y and z properties");

  std::vector<std::int32_t> poly;
  std::size_t polygons = 0, skippedSmall = 0;
  auto addFace = [&](std::size_t f) {
    for (std::int32_t v : poly)
      if (v < 0 || std::size_t(v) >= vertexElement->count)
        failInput(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + ", but there are " +
                            std::to_string(vertexElement->count) + " vertices");
    if (poly.size() > 3) ++polygons;
    if (!fanTriangulate(poly, m.triangles)) ++skippedSmall;
  };

  if (enc == Encoding::Ascii) {
    TextScanner s(bytes, file);
    s.seek(h.offset());
    for (const Element& e : elements) {
      const bool isVertex = &e == vertexElement, isFace = e.name == "face";
      if (isVertex) m.points.resize(e.count);
      for (std::size_t i = 0; i < e.count; ++i) {
        Vec3 p = Vec3::Zero();
        for (std::size_t k = 0; k < e.props.size(); ++k) {
          const Property& prop = e.props[k];
          if (prop.isList) {
            const std::int64_t n = s.integer();
            if (n < 0 || n > 1000000) s.fail("a list of " + std::to_string(n) + " values");
            const bool keep = isFace && isIndexList(prop);
            if (keep) poly.resize(std::size_t(n));
            for (std::int64_t j = 0; j < n; ++j) {
              if (keep) poly[j] = std::int32_t(s.integer());
              else s.real();
            }
            if (keep) addFace(i);
          } else {
            const double v = s.real();
            for (int c = 0; c < 3; ++c)
              if (isVertex && int(k) == xyz[c]) p[c] = v;
          }
        }
        if (isVertex) {
          checkFinite(p, i, s);
          m.points[i] = p;
        }
      }
    }
  } else {
    BinaryReader r(bytes, file, h.offset(), enc == Encoding::Big);
    for (const Element& e : elements) {
      const bool isVertex = &e == vertexElement, isFace = e.name == "face";
      bool fixed = true;
      std::size_t stride = 0;
      for (const Property& p : e.props) {
        if (p.isList) fixed = false;
        else stride += sizeOf(p.type);
      }
      if (fixed) r.need(stride * e.count, ("the '" + e.name + "' elements").c_str());
      if (isVertex) m.points.resize(e.count);
      for (std::size_t i = 0; i < e.count; ++i) {
        Vec3 p = Vec3::Zero();
        for (std::size_t k = 0; k < e.props.size(); ++k) {
          const Property& prop = e.props[k];
          if (prop.isList) {
            const double nd = readBinary(r, prop.countType);
            if (nd < 0 || nd > 1000000) r.fail("a list of " + std::to_string(nd) + " values");
            const std::size_t n = std::size_t(nd);
            if (isFace && isIndexList(prop)) {
              poly.resize(n);
              for (std::size_t j = 0; j < n; ++j) poly[j] = std::int32_t(readBinary(r, prop.type));
              addFace(i);
            } else {
              r.skip(n * sizeOf(prop.type), "a list property");
            }
          } else {
            const double v = readBinary(r, prop.type);
            for (int c = 0; c < 3; ++c)
              if (isVertex && int(k) == xyz[c]) p[c] = v;
          }
        }
        if (isVertex) {
          checkFinite(p, i, file);
          m.points[i] = p;
        }
      }
    }
  }
  if (polygons) m.warnings.push_back(std::to_string(polygons) + " polygons with more than 3 vertices were split into triangles");
  if (skippedSmall) m.warnings.push_back(std::to_string(skippedSmall) + " faces with fewer than 3 vertices were skipped");
  return m;
}

std::string writePly(const MeshArrays& m, bool binary) {
  ByteWriter w(false);
  w.text("ply\nformat ");
  w.text(binary ? "binary_little_endian" : "ascii");
  w.text(" 1.0\ncomment written by bimesh\nelement vertex ");
  w.number(m.points.size());
  w.text("\nproperty double x\nproperty double y\nproperty double z\nelement face ");
  w.number(m.triangles.size());
  w.text("\nproperty list uchar int vertex_indices\nend_header\n");
  if (binary) {
    w.out.reserve(w.out.size() + m.points.size() * 24 + m.triangles.size() * 13);
    for (const Vec3& p : m.points) {
      w.put(p.x());
      w.put(p.y());
      w.put(p.z());
    }
    for (const Triangle& t : m.triangles) {
      w.put(std::uint8_t(3));
      for (auto v : t) w.put(std::int32_t(v));
    }
  } else {
    for (const Vec3& p : m.points) {
      w.number(p.x());
      w.text(" ");
      w.number(p.y());
      w.text(" ");
      w.number(p.z());
      w.text("\n");
    }
    for (const Triangle& t : m.triangles) {
      w.text("3 ");
      w.number(t[0]);
      w.text(" ");
      w.number(t[1]);
      w.text(" ");
      w.number(t[2]);
      w.text("\n");
    }
  }
  return std::move(w.out);
}

}  // namespace bimesh::io
