// SPDX-License-Identifier: MIT
/// ladle-mesh step 1: mold CAD import. Binary STL is parsed here (its header may start with
/// "solid", so the format is decided by size); ASCII STL, OBJ and the rest go through assimp.
/// Coincident vertices are welded because STL stores every face's corners separately.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "ladle/core/error.hpp"
#include "ladle/geometry/mold_surface.hpp"

namespace ladle::geometry {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::string triangle_place(size_t k) { return "triangle " + std::to_string(k + 1); }

/// Corners of every triangle, three per face, not yet welded.
using CornerList = std::vector<Vec3>;

CornerList read_binary_stl(const std::string& bytes, const std::string& file) {
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  CornerList corners;
  corners.reserve(size_t(n) * 3);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + 84 + size_t(t) * 50;
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * c, 12);
      Vec3 p(xyz[0], xyz[1], xyz[2]);
      if (!finite(p)) throw InputError(file, triangle_place(t), "corner " + std::to_string(c + 1) + " has a coordinate that is not a finite number");
      corners.push_back(p);
    }
  }
  return corners;
}

/// ASCII STL, read here rather than by assimp so that every error names its line and facet
/// (assimp skips a facet short of a vertex and reads "nan" without a word).
CornerList read_ascii_stl(const std::string& bytes, const std::string& file) {
  std::istringstream in(bytes);
  std::string line;
  CornerList corners;
  int line_no = 0, facet_no = 0, in_facet = 0;
  bool ended = false;  // "endsolid" seen after the last facet
  auto at = [&](int n) { return "line " + std::to_string(n); };
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    std::transform(tag.begin(), tag.end(), tag.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (tag == "facet") {
      ++facet_no;
      in_facet = 0;
      ended = false;
    } else if (tag == "endsolid") {
      ended = true;
    } else if (tag == "vertex") {
      double xyz[3];
      for (double& v : xyz) {
        std::string item;
        char* end = nullptr;
        if (!(ls >> item) || (v = std::strtod(item.c_str(), &end), end != item.c_str() + item.size()))
          throw InputError(file, at(line_no), "vertex needs three numbers");
        v = double(static_cast<float>(v));  // STL coordinates are 32-bit floats, as in the binary format
        if (!std::isfinite(v)) throw InputError(file, at(line_no), "vertex coordinate is not a finite number");
      }
      if (++in_facet > 3)
        throw InputError(file, at(line_no), "facet " + std::to_string(facet_no) + " has more than 3 vertices");
      corners.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (tag == "endloop") {
      if (in_facet != 3)
        throw InputError(file, at(line_no), "facet " + std::to_string(facet_no) + " has " + std::to_string(in_facet) +
                                                (in_facet == 1 ? " vertex" : " vertices") + ", a triangle needs 3");
    }
  }
  if (corners.size() % 3 != 0) throw InputError(file, at(line_no), "ends inside a facet (truncated?)");
  if (facet_no == 0) throw InputError(file, "", "ASCII STL holds no facets");
  if (!ended) throw InputError(file, at(line_no), "ends without 'endsolid' (truncated?)");
  return corners;
}

/// OBJ face indices are checked here, before assimp, so an error can name its line.
void validate_obj(const std::string& bytes, const std::string& file) {
  std::istringstream in(bytes);
  std::string line;
  long vertices = 0;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      double x, y, z;
      if (!(ls >> x >> y >> z)) throw InputError(file, "line " + std::to_string(line_no), "vertex needs three numbers");
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw InputError(file, "line " + std::to_string(line_no), "vertex coordinate is not a finite number");
      ++vertices;
    } else if (tag == "f") {
      std::string item;
      int count = 0;
      while (ls >> item) {
        long idx = 0;
        try {
          idx = std::stol(item.substr(0, item.find('/')));
        } catch (const std::exception&) {
          throw InputError(file, "line " + std::to_string(line_no), "face index '" + item + "' is not a number");
        }
        long resolved = idx < 0 ? vertices + idx + 1 : idx;
        if (idx == 0 || resolved < 1 || resolved > vertices)
          throw InputError(file, "line " + std::to_string(line_no),
                           "face index " + std::to_string(idx) + " refers to no vertex (" + std::to_string(vertices) +
                               " defined so far)");
        ++count;
      }
      if (count < 3) throw InputError(file, "line " + std::to_string(line_no), "face needs at least three vertices");
    }
  }
}

CornerList read_with_assimp(const std::string& bytes, const std::string& file, const std::string& ext) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                                     aiProcess_JoinIdenticalVertices | aiProcess_Triangulate,
                                                     ext.empty() ? "" : ext.c_str() + 1);
  if (!scene) {
    // assimp names the in-memory buffer "$$$___magic___$$$.<ext>": say "the file" instead.
    std::string why = importer.GetErrorString();
    for (size_t at = why.find("\"$$$___magic___$$$"); at != std::string::npos; at = why.find("\"$$$___magic___$$$")) {
      size_t end = why.find('"', at + 1);
      why.replace(at, end == std::string::npos ? std::string::npos : end + 1 - at, "the file");
    }
    while (!why.empty() && (why.back() == '.' || why.back() == '\n' || why.back() == ' ')) why.pop_back();
    throw InputError(file, "", "cannot read the mold: " + why);
  }
  CornerList corners;
  size_t face_no = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (int c = 0; c < 3; ++c) {
        unsigned vi = face.mIndices[c];
        if (vi >= mesh->mNumVertices) throw InputError(file, triangle_place(face_no), "refers to a missing vertex");
        const aiVector3D& v = mesh->mVertices[vi];
        Vec3 p(v.x, v.y, v.z);
        if (!finite(p)) throw InputError(file, triangle_place(face_no), "has a coordinate that is not a finite number");
        corners.push_back(p);
      }
      ++face_no;
    }
  }
  return corners;
}

/// Welds corners closer than `eps` (a hash grid of cell eps, 27 neighbour cells).
TriangleSurface weld(const CornerList& corners, Real eps) {
  struct KeyHash {
    size_t operator()(const std::array<std::int64_t, 3>& k) const {
      return size_t(k[0] * 73856093) ^ size_t(k[1] * 19349663) ^ size_t(k[2] * 83492791);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, KeyHash> grid;
  TriangleSurface s;
  auto key_of = [&](const Vec3& p) {
    return std::array<std::int64_t, 3>{std::int64_t(std::floor(p.x() / eps)), std::int64_t(std::floor(p.y() / eps)),
                                       std::int64_t(std::floor(p.z() / eps))};
  };
  std::vector<int> ids(corners.size());
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec3& p = corners[k];
    auto key = key_of(p);
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (int v : it->second)
            if ((s.vertices[v] - p).norm() <= eps) {
              found = v;
              break;
            }
        }
    if (found < 0) {
      found = int(s.vertices.size());
      s.vertices.push_back(p);
      grid[key].push_back(found);
    }
    ids[k] = found;
  }
  for (size_t t = 0; t + 2 < ids.size(); t += 3) s.triangles.push_back({ids[t], ids[t + 1], ids[t + 2]});
  return s;
}

}  // namespace

TriangleSurface import_mold(const std::filesystem::path& path, Real metres_per_unit) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(file, "", "is a directory, expected a mold file (.stl, .obj)");
  if (!std::filesystem::exists(path, ec)) throw InputError(file, "", "mold file does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open the mold file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return import_mold_bytes(bytes, lower_extension(path), file, metres_per_unit);
}

TriangleSurface import_mold_bytes(const std::string& bytes, const std::string& ext, const std::string& file,
                                  Real metres_per_unit) {
  if (bytes.empty()) throw InputError(file, "", "mold file is empty");
  CornerList corners;
  if (ext == ".stl") {
    // Binary is decided by size alone: real binary files often begin with "solid" too.
    bool binary = false;
    std::uint32_t n = 0;
    if (bytes.size() >= 84) {
      std::memcpy(&n, bytes.data() + 80, 4);
      binary = bytes.size() == 84 + 50 * std::uint64_t(n);
    }
    size_t first = bytes.find_first_not_of(" \t\r\n");
    bool says_solid = first != std::string::npos && bytes.compare(first, 5, "solid") == 0;
    if (binary) {
      corners = read_binary_stl(bytes, file);
    } else if (says_solid && (bytes.find("facet") != std::string::npos || bytes.size() < 84)) {
      corners = read_ascii_stl(bytes, file);
    } else if (bytes.size() < 84) {
      throw InputError(file, "", "too short for a binary STL (" + std::to_string(bytes.size()) +
                                     " bytes, the header alone is 84) and not ASCII STL");
    } else {
      throw InputError(file, "", "binary STL is truncated or padded: its header announces " + std::to_string(n) +
                                     " triangles (" + std::to_string(84 + 50 * std::uint64_t(n)) +
                                     " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
    }
  } else {
    if (ext != ".obj" && !Assimp::Importer().IsExtensionSupported(ext))
      throw InputError(file, "", "unknown mold format '" + ext + "' (use .stl or .obj)");
    if (ext == ".obj") validate_obj(bytes, file);
    corners = read_with_assimp(bytes, file, ext);
  }
  if (corners.empty()) throw InputError(file, "", "mold file holds no triangles");
  for (Vec3& p : corners) p *= metres_per_unit;

  Vec3 lo = corners[0], hi = corners[0];
  for (const Vec3& p : corners) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // STL repeats a vertex bit-identically in every face, so a tiny relative tolerance suffices.
  Real eps = std::max(1e-9 * (hi - lo).norm(), 1e-15);
  return weld(corners, eps);
}

std::string MoldUnits::where(const Vec3& p) const {
  char buf[160];
  Vec3 q = p / metres_per_unit;
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g) %s", q.x(), q.y(), q.z(), name.c_str());
  return buf;
}

}  // namespace ladle::geometry
