// Gmsh .msh files, versions 2.2 and 4.1, ASCII and binary. Markers: the physical tag of an
// element (or, in 4.1 without physical groups, the tag of its entity).

#include "io/Formats.h"

#include "util/Text.h"

#include <map>
#include <unordered_map>

namespace bimesh::io {
namespace {

int nodesPerElement(int type) {
  static const int kNodes[] = {0, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1, 8, 20, 15, 13, 9, 10, 12, 15, 15,
                               21, 4, 5, 6, 20, 35, 56};
  return type > 0 && type < int(std::size(kNodes)) ? kNodes[type] : -1;
}

class GmshReader {
public:
  GmshReader(std::string_view bytes, const std::string& file) : bytes_(bytes), s_(bytes, file), file_(file) {}

  MeshArrays read() {
    bool haveFormat = false;
    while (!s_.atEnd()) {
      const std::string_view section = s_.token();
      if (section == "$MeshFormat") {
        format();
        haveFormat = true;
      } else if (!haveFormat) {
        s_.fail("not a Gmsh mesh: expected $MeshFormat, found '" + std::string(section.substr(0, 30)) + "'");
      } else if (section == "$Entities") {
        entities();
      } else if (section == "$Nodes") {
        version_ >= 4 ? nodes41() : nodes22();
      } else if (section == "$Elements") {
        version_ >= 4 ? elements41() : elements22();
      } else if (!section.empty() && section[0] == '$') {
        skipSection(section.substr(1));
      } else {
        s_.fail("expected a section such as $Nodes, found '" + std::string(section.substr(0, 30)) + "'");
      }
    }
    if (!haveFormat) s_.fail("no $MeshFormat section");
    if (skipped_) m_.warnings.push_back(std::to_string(skipped_) + " elements that are neither triangles nor tetrahedra were skipped");
    if (m_.points.empty()) failInput(file_, "the mesh has no nodes");
    return std::move(m_);
  }

private:
  void format() {
    version_ = s_.real();
    const std::int64_t fileType = s_.integer();
    const std::int64_t dataSize = s_.integer();
    if (!(version_ >= 2.0 && version_ < 3.0) && !(version_ >= 4.1 && version_ < 5.0))
      s_.fail("MSH version " + util::formatDouble(version_) + " is not supported (2.2 and 4.1 are)");
    binary_ = fileType == 1;
    if (binary_ && dataSize != 8) s_.fail("binary MSH with " + std::to_string(dataSize) + "-byte sizes is not supported");
    if (binary_) {
      s_.skipLine();
      BinaryReader r(bytes_, file_, s_.offset(), false);
      const std::int32_t one = r.read<std::int32_t>("the endianness marker");
      if (one != 1) {
        r.setBigEndian(true);
        bigEndian_ = true;
      }
      s_.seek(r.offset());
    }
    s_.expect("$EndMeshFormat");
  }

  void skipSection(std::string_view name) {
    const std::string end = "$End" + std::string(name);
    const std::size_t at = bytes_.find(end, s_.offset());
    if (at == std::string_view::npos) s_.fail("section $" + std::string(name) + " has no " + end);
    s_.seek(at + end.size());
  }

  BinaryReader binary() {
    s_.skipLine();
    return BinaryReader(bytes_, file_, s_.offset(), bigEndian_);
  }
  void endBinary(const BinaryReader& r, std::string_view end) {
    s_.seek(r.offset());
    s_.expect(end);
  }

  void entities() {
    if (binary_) {
      BinaryReader r = binary();
      std::uint64_t counts[4];
      for (auto& c : counts) c = r.read<std::uint64_t>("entity counts");
      for (int dim = 0; dim < 4; ++dim) {
        if (counts[dim] > bytes_.size()) r.fail("impossible entity count");
        for (std::uint64_t e = 0; e < counts[dim]; ++e) {
          const std::int32_t tag = r.read<std::int32_t>("an entity tag");
          r.skip(dim == 0 ? 24 : 48, "an entity box");
          const std::uint64_t nPhys = r.read<std::uint64_t>("a physical tag count");
          if (nPhys > 1000) r.fail("impossible physical tag count");
          for (std::uint64_t k = 0; k < nPhys; ++k) {
            const std::int32_t phys = r.read<std::int32_t>("a physical tag");
            if (k == 0) physical_[{dim, tag}] = phys;
          }
          if (dim > 0) {
            const std::uint64_t nb = r.read<std::uint64_t>("a bounding entity count");
            if (nb > bytes_.size()) r.fail("impossible bounding entity count");
            r.skip(nb * 4, "bounding entities");
          }
        }
      }
      endBinary(r, "$EndEntities");
      return;
    }
    std::size_t counts[4];
    for (auto& c : counts) c = s_.count("an entity count", 8);
    for (int dim = 0; dim < 4; ++dim) {
      for (std::size_t e = 0; e < counts[dim]; ++e) {
        const std::int64_t tag = s_.integer();
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) s_.real();
        const std::size_t nPhys = s_.count("a physical tag count", 2);
        for (std::size_t k = 0; k < nPhys; ++k) {
          const std::int64_t phys = s_.integer();
          if (k == 0) physical_[{dim, std::int32_t(tag)}] = std::int32_t(phys);
        }
        if (dim > 0) {
          const std::size_t nb = s_.count("a bounding entity count", 2);
          for (std::size_t k = 0; k < nb; ++k) s_.integer();
        }
      }
    }
    s_.expect("$EndEntities");
  }

  void addNode(std::int64_t tag, const Vec3& p) {
    if (tag < 1) failInput(file_, "node tag " + std::to_string(tag) + " is not positive");
    checkFinite(p, m_.points.size(), file_);
    if (!nodeIndex_.emplace(tag, std::int32_t(m_.points.size())).second)
      failInput(file_, "node " + std::to_string(tag) + " is defined twice");
    m_.points.push_back(p);
  }

  std::int32_t node(std::int64_t tag) const {
    auto it = nodeIndex_.find(tag);
    if (it == nodeIndex_.end()) failInput(file_, "an element refers to node " + std::to_string(tag) + ", which is not defined");
    return it->second;
  }

  void nodes22() {
    const std::size_t n = s_.count("the node count", binary_ ? 28 : 8);
    nodeIndex_.reserve(n);
    m_.points.reserve(n);
    if (binary_) {
      BinaryReader r = binary();
      for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t tag = r.read<std::int32_t>("a node tag");
        Vec3 p;
        for (int c = 0; c < 3; ++c) p[c] = r.read<double>("node coordinates");
        addNode(tag, p);
      }
      endBinary(r, "$EndNodes");
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t tag = s_.integer();
      Vec3 p;
      p.x() = s_.real();
      p.y() = s_.real();
      p.z() = s_.real();
      addNode(tag, p);
    }
    s_.expect("$EndNodes");
  }

  void nodes41() {
    if (binary_) {
      BinaryReader r = binary();
      const std::uint64_t blocks = r.read<std::uint64_t>("the node block count");
      const std::uint64_t total = r.read<std::uint64_t>("the node count");
      r.read<std::uint64_t>("the minimum node tag");
      r.read<std::uint64_t>("the maximum node tag");
      if (total > bytes_.size() / 32 + 1 || blocks > total + 1) r.fail("the node count " + std::to_string(total) + " is impossible for the file size");
      nodeIndex_.reserve(total);
      m_.points.reserve(total);
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::int32_t dim = r.read<std::int32_t>("an entity dimension");
        r.read<std::int32_t>("an entity tag");
        const std::int32_t parametric = r.read<std::int32_t>("the parametric flag");
        const std::uint64_t n = r.read<std::uint64_t>("a block node count");
        if (n > total) r.fail("a node block is larger than the node count");
        std::vector<std::uint64_t> tags(n);
        for (auto& t : tags) t = r.read<std::uint64_t>("node tags");
        for (std::uint64_t i = 0; i < n; ++i) {
          Vec3 p;
          for (int c = 0; c < 3; ++c) p[c] = r.read<double>("node coordinates");
          if (parametric) r.skip(8 * std::size_t(std::clamp(dim, 0, 3)), "parametric coordinates");
          addNode(std::int64_t(tags[i]), p);
        }
      }
      endBinary(r, "$EndNodes");
      return;
    }
    const std::size_t blocks = s_.count("the node block count", 8);
    const std::size_t total = s_.count("the node count", 8);
    s_.integer();
    s_.integer();
    nodeIndex_.reserve(total);
    m_.points.reserve(total);
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::int64_t dim = s_.integer();
      s_.integer();
      const std::int64_t parametric = s_.integer();
      const std::size_t n = s_.count("a block node count", 8);
      std::vector<std::int64_t> tags(n);
      for (auto& t : tags) t = s_.integer();
      for (std::size_t i = 0; i < n; ++i) {
        Vec3 p;
        p.x() = s_.real();
        p.y() = s_.real();
        p.z() = s_.real();
        if (parametric)
          for (std::int64_t k = 0; k < std::min<std::int64_t>(dim, 3); ++k) s_.real();
        addNode(tags[i], p);
      }
    }
    s_.expect("$EndNodes");
  }

  void addElement(int type, const std::int64_t* nodes, std::int32_t marker) {
    if (type == 2 || type == 9) {
      m_.triangles.push_back({node(nodes[0]), node(nodes[1]), node(nodes[2])});
      m_.triangleMarkers.push_back(marker);
    } else if (type == 4 || type == 11) {
      m_.tets.push_back({node(nodes[0]), node(nodes[1]), node(nodes[2]), node(nodes[3])});
      m_.tetRegions.push_back(marker);
    } else if (type != 15 && type != 1 && type != 8) {
      ++skipped_;
    }
  }

  void elements22() {
    const std::size_t n = s_.count("the element count", binary_ ? 12 : 6);
    std::vector<std::int64_t> nodes;
    if (binary_) {
      BinaryReader r = binary();
      std::size_t done = 0;
      while (done < n) {
        const std::int32_t type = r.read<std::int32_t>("an element type");
        const std::int32_t count = r.read<std::int32_t>("an element count");
        const std::int32_t ntags = r.read<std::int32_t>("a tag count");
        const int nn = nodesPerElement(type);
        if (nn < 0) r.fail("unknown element type " + std::to_string(type));
        if (count < 0 || std::size_t(count) > n - done || ntags < 0 || ntags > 100) r.fail("impossible element block header");
        nodes.resize(nn);
        for (std::int32_t e = 0; e < count; ++e) {
          r.read<std::int32_t>("an element tag");
          std::int32_t phys = 0;
          for (std::int32_t k = 0; k < ntags; ++k) {
            const std::int32_t t = r.read<std::int32_t>("element tags");
            if (k == 0) phys = t;
          }
          for (auto& v : nodes) v = r.read<std::int32_t>("element nodes");
          addElement(type, nodes.data(), phys);
        }
        done += std::size_t(count);
      }
      endBinary(r, "$EndElements");
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      s_.integer();
      const std::int64_t type = s_.integer();
      const std::size_t ntags = s_.count("an element tag count", 2);
      std::int32_t phys = 0;
      for (std::size_t k = 0; k < ntags; ++k) {
        const std::int64_t t = s_.integer();
        if (k == 0) phys = std::int32_t(t);
      }
      const int nn = nodesPerElement(int(type));
      if (nn < 0) s_.fail("unknown element type " + std::to_string(type));
      nodes.resize(nn);
      for (auto& v : nodes) v = s_.integer();
      addElement(int(type), nodes.data(), phys);
    }
    s_.expect("$EndElements");
  }

  std::int32_t markerOf(int dim, std::int32_t entity) const {
    auto it = physical_.find({dim, entity});
    return it != physical_.end() ? it->second : entity;
  }

  void elements41() {
    std::vector<std::int64_t> nodes;
    if (binary_) {
      BinaryReader r = binary();
      const std::uint64_t blocks = r.read<std::uint64_t>("the element block count");
      const std::uint64_t total = r.read<std::uint64_t>("the element count");
      r.read<std::uint64_t>("the minimum element tag");
      r.read<std::uint64_t>("the maximum element tag");
      if (total > bytes_.size() / 16 + 1 || blocks > total + 1) r.fail("the element count " + std::to_string(total) + " is impossible for the file size");
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::int32_t dim = r.read<std::int32_t>("an entity dimension");
        const std::int32_t entity = r.read<std::int32_t>("an entity tag");
        const std::int32_t type = r.read<std::int32_t>("an element type");
        const std::uint64_t n = r.read<std::uint64_t>("a block element count");
        const int nn = nodesPerElement(type);
        if (nn < 0) r.fail("unknown element type " + std::to_string(type));
        if (n > total) r.fail("an element block is larger than the element count");
        nodes.resize(nn);
        const std::int32_t marker = markerOf(dim, entity);
        for (std::uint64_t e = 0; e < n; ++e) {
          r.read<std::uint64_t>("an element tag");
          for (auto& v : nodes) v = std::int64_t(r.read<std::uint64_t>("element nodes"));
          addElement(type, nodes.data(), marker);
        }
      }
      endBinary(r, "$EndElements");
      return;
    }
    const std::size_t blocks = s_.count("the element block count", 8);
    s_.count("the element count", 4);
    s_.integer();
    s_.integer();
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::int64_t dim = s_.integer();
      const std::int64_t entity = s_.integer();
      const std::int64_t type = s_.integer();
      const std::size_t n = s_.count("a block element count", 4);
      const int nn = nodesPerElement(int(type));
      if (nn < 0) s_.fail("unknown element type " + std::to_string(type));
      nodes.resize(nn);
      const std::int32_t marker = markerOf(int(dim), std::int32_t(entity));
      for (std::size_t e = 0; e < n; ++e) {
        s_.integer();
        for (auto& v : nodes) v = s_.integer();
        addElement(int(type), nodes.data(), marker);
      }
    }
    s_.expect("$EndElements");
  }

  std::string_view bytes_;
  TextScanner s_;
  std::string file_;
  double version_ = 0;
  bool binary_ = false, bigEndian_ = false;
  std::map<std::pair<int, std::int32_t>, std::int32_t> physical_;
  std::unordered_map<std::int64_t, std::int32_t> nodeIndex_;
  MeshArrays m_;
  std::size_t skipped_ = 0;
};

const char* physicalName(int dim, std::int32_t tag) {
  if (dim == 2) return tag == kMarkerStructureSurface ? "structure_surface" : tag == kMarkerOuterBoundary ? "outer_boundary" : nullptr;
  return tag == kRegionInside ? "inside" : tag == kRegionOutside ? "outside" : nullptr;
}

// Gmsh tags must be positive: markers <= 0 are shifted past the largest one.
std::vector<std::int32_t> positiveTags(const std::vector<std::int32_t>& values, std::size_t count) {
  std::vector<std::int32_t> out = values.empty() ? std::vector<std::int32_t>(count, 1) : values;
  std::int32_t maxTag = 0;
  for (auto v : out) maxTag = std::max(maxTag, v);
  for (auto& v : out)
    if (v <= 0) v = maxTag + 1 - v;
  return out;
}

}  // namespace

MeshArrays readGmsh(std::string_view bytes, const std::string& file) { return GmshReader(bytes, file).read(); }

std::string writeGmsh(const MeshArrays& m, const std::string& version) {
  if (version != "4.1" && version != "2.2")
    throw ParamError("MSH version '" + version + "' cannot be written (4.1 and 2.2 can)");
  const std::vector<std::int32_t> triTags = positiveTags(m.triangleMarkers, m.triangles.size());
  const std::vector<std::int32_t> tetTags = positiveTags(m.tetRegions, m.tets.size());
  std::map<std::int32_t, std::vector<std::size_t>> surfaces, volumes;  // tag -> elements
  for (std::size_t i = 0; i < m.triangles.size(); ++i) surfaces[triTags[i]].push_back(i);
  for (std::size_t i = 0; i < m.tets.size(); ++i) volumes[tetTags[i]].push_back(i);

  ByteWriter w;
  w.text("$MeshFormat\n");
  w.text(version);
  w.text(" 0 8\n$EndMeshFormat\n");
  std::vector<std::tuple<int, std::int32_t, std::string>> names;
  for (const auto& [tag, list] : surfaces) {
    const char* n = physicalName(2, tag);
    names.emplace_back(2, tag, n ? n : "surface_" + std::to_string(tag));
  }
  for (const auto& [tag, list] : volumes) {
    const char* n = physicalName(3, tag);
    names.emplace_back(3, tag, n ? n : "region_" + std::to_string(tag));
  }
  w.text("$PhysicalNames\n");
  w.number(names.size());
  w.text("\n");
  for (const auto& [dim, tag, name] : names) {
    w.number(dim);
    w.text(" ");
    w.number(tag);
    w.text(" \"" + name + "\"\n");
  }
  w.text("$EndPhysicalNames\n");

  auto point = [&](const Vec3& p) {
    w.number(p.x()); w.text(" "); w.number(p.y()); w.text(" "); w.number(p.z());
  };

  if (version == "2.2") {
    w.text("$Nodes\n");
    w.number(m.points.size());
    w.text("\n");
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      w.number(i + 1);
      w.text(" ");
      point(m.points[i]);
      w.text("\n");
    }
    w.text("$EndNodes\n$Elements\n");
    w.number(m.triangles.size() + m.tets.size());
    w.text("\n");
    std::size_t id = 1;
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      w.number(id++);
      w.text(" 2 2 ");
      w.number(triTags[i]); w.text(" "); w.number(triTags[i]);
      for (auto v : m.triangles[i]) { w.text(" "); w.number(v + 1); }
      w.text("\n");
    }
    for (std::size_t i = 0; i < m.tets.size(); ++i) {
      w.number(id++);
      w.text(" 4 2 ");
      w.number(tetTags[i]); w.text(" "); w.number(tetTags[i]);
      for (auto v : m.tets[i]) { w.text(" "); w.number(v + 1); }
      w.text("\n");
    }
    w.text("$EndElements\n");
    return std::move(w.out);
  }

  // 4.1: one surface entity per boundary marker, one volume entity per region; all nodes are
  // classified on the first volume (or the first surface of a surface mesh).
  BoundingBox box;
  for (const Vec3& p : m.points) box.extend(p);
  if (box.empty()) box.extend(Vec3::Zero());
  auto boxText = [&]() {
    point(box.min);
    w.text(" ");
    point(box.max);
  };
  w.text("$Entities\n0 0 ");
  w.number(surfaces.size());
  w.text(" ");
  w.number(volumes.size());
  w.text("\n");
  for (const auto& [tag, list] : surfaces) {
    w.number(tag);
    w.text(" ");
    boxText();
    w.text(" 1 ");
    w.number(tag);
    w.text(" 0\n");
  }
  for (const auto& [tag, list] : volumes) {
    w.number(tag);
    w.text(" ");
    boxText();
    w.text(" 1 ");
    w.number(tag);
    w.text(" ");
    w.number(surfaces.size());
    for (const auto& [stag, slist] : surfaces) {
      w.text(" ");
      w.number(stag);
    }
    w.text("\n");
  }
  w.text("$EndEntities\n$Nodes\n");
  const std::size_t n = m.points.size();
  const int nodeDim = volumes.empty() ? 2 : 3;
  const std::int32_t nodeEntity = volumes.empty() ? (surfaces.empty() ? 1 : surfaces.begin()->first) : volumes.begin()->first;
  w.text(n ? "1 " : "0 ");
  w.number(n);
  w.text(" ");
  w.number(n ? 1 : 0);
  w.text(" ");
  w.number(n);
  w.text("\n");
  if (n) {
    w.number(nodeDim);
    w.text(" ");
    w.number(nodeEntity);
    w.text(" 0 ");
    w.number(n);
    w.text("\n");
    for (std::size_t i = 0; i < n; ++i) {
      w.number(i + 1);
      w.text("\n");
    }
    for (const Vec3& p : m.points) {
      point(p);
      w.text("\n");
    }
  }
  w.text("$EndNodes\n$Elements\n");
  const std::size_t total = m.triangles.size() + m.tets.size();
  w.number(surfaces.size() + volumes.size());
  w.text(" ");
  w.number(total);
  w.text(" ");
  w.number(total ? 1 : 0);
  w.text(" ");
  w.number(total);
  w.text("\n");
  std::size_t id = 1;
  for (const auto& [tag, list] : surfaces) {
    w.text("2 ");
    w.number(tag);
    w.text(" 2 ");
    w.number(list.size());
    w.text("\n");
    for (std::size_t i : list) {
      w.number(id++);
      for (auto v : m.triangles[i]) { w.text(" "); w.number(v + 1); }
      w.text("\n");
    }
  }
  for (const auto& [tag, list] : volumes) {
    w.text("3 ");
    w.number(tag);
    w.text(" 4 ");
    w.number(list.size());
    w.text("\n");
    for (std::size_t i : list) {
      w.number(id++);
      for (auto v : m.tets[i]) { w.text(" "); w.number(v + 1); }
      w.text("\n");
    }
  }
  w.text("$EndElements\n");
  return std::move(w.out);
}

}  // namespace bimesh::io
