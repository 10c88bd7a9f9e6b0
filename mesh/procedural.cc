// SPDX-License-Identifier: Apache-2.0
// Procedural animations (ddcodec/procedural.h). Each kind is a rest mesh (connectivity plus
// per-vertex parameters) and a deformation evaluated per frame at time t = f / 30 (seconds at
// 30 frames per second), so more frames make a longer animation, not a slower one. Seeded
// values come from SplitMix64 (std:: distributions are implementation-defined).
#include "ddcodec/procedural.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <new>
#include <string>
#include <vector>

#include "base/status_builders.h"

namespace ddc::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFramesPerSecond = 30.0;

// SplitMix64 (Steele, Lea, Flood 2014): a tiny, well-mixed, portable generator.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0);
  }
  int Integer(int lo, int hi) {  // uniform in [lo, hi]
    return lo + static_cast<int>(Next() % static_cast<uint64_t>(hi - lo + 1));
  }

 private:
  uint64_t state_;
};

struct Vec3 {
  double x, y, z;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 Cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 Normalized(Vec3 a) { return (1.0 / std::sqrt(Dot(a, a))) * a; }

void Store(AnimatedMesh* mesh, uint32_t f, uint32_t v, Vec3 p) {
  float* out = mesh->frame(f) + size_t{v} * 3;
  out[0] = static_cast<float>(p.x);
  out[1] = static_cast<float>(p.y);
  out[2] = static_cast<float>(p.z);
}

void AddTriangle(std::vector<uint32_t>* t, uint32_t a, uint32_t b, uint32_t c) {
  t->push_back(a);
  t->push_back(b);
  t->push_back(c);
}

// Triangles of a (columns x rows) grid of quads over vertex(i, j) = first + j * stride + i,
// with column i wrapping when wrap_columns; orientation (+i) x (+j).
void GridTriangles(uint32_t first, uint32_t columns, uint32_t rows, uint32_t stride,
                   bool wrap_columns, std::vector<uint32_t>* t) {
  for (uint32_t j = 0; j < rows; ++j) {
    for (uint32_t i = 0; i < columns; ++i) {
      const uint32_t i1 = wrap_columns ? (i + 1) % stride : i + 1;
      const uint32_t v00 = first + j * stride + i;
      const uint32_t v10 = first + j * stride + i1;
      const uint32_t v01 = first + (j + 1) * stride + i;
      const uint32_t v11 = first + (j + 1) * stride + i1;
      AddTriangle(t, v00, v10, v11);
      AddTriangle(t, v00, v11, v01);
    }
  }
}

// Geodesic sphere: an icosahedron with every edge split into `frequency` segments, projected
// onto the unit sphere. Triangles outward (counter-clockwise seen from outside).
void GeodesicSphere(uint32_t frequency, std::vector<Vec3>* unit, std::vector<uint32_t>* tris) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> corners;
  for (int a : {-1, 1}) {
    for (int b : {-1, 1}) {
      corners.push_back({0.0 + a, phi * b, 0.0});
      corners.push_back({0.0, 0.0 + a, phi * b});
      corners.push_back({phi * b, 0.0, 0.0 + a});
    }
  }
  // The 20 faces are the vertex triples at mutual distance 2 (the edge length), oriented
  // outward.
  std::vector<std::array<uint32_t, 3>> faces;
  auto adjacent = [&](uint32_t i, uint32_t j) {
    const Vec3 d = corners[i] - corners[j];
    return std::fabs(Dot(d, d) - 4.0) < 1e-9;
  };
  for (uint32_t i = 0; i < 12; ++i) {
    for (uint32_t j = i + 1; j < 12; ++j) {
      for (uint32_t k = j + 1; k < 12; ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const Vec3 n = Cross(corners[j] - corners[i], corners[k] - corners[i]);
        if (Dot(n, corners[i] + corners[j] + corners[k]) > 0) {
          faces.push_back({i, j, k});
        } else {
          faces.push_back({i, k, j});
        }
      }
    }
  }
  // Points are keyed by their (corner, weight) pairs sorted by corner, so a point on a shared
  // edge or corner is the same vertex from every face, computed in one canonical order.
  std::map<std::array<uint32_t, 6>, uint32_t> index_of;
  const uint32_t n = frequency;
  auto vertex = [&](const std::array<uint32_t, 3>& face, uint32_t i, uint32_t j) {
    std::array<std::pair<uint32_t, uint32_t>, 3> w = {
        {{face[0], n - i - j}, {face[1], i}, {face[2], j}}};
    std::sort(w.begin(), w.end());
    std::array<uint32_t, 6> key{};
    size_t used = 0;
    for (const auto& [corner, weight] : w) {
      if (weight == 0) continue;
      key[used++] = corner + 1;
      key[used++] = weight;
    }
    auto [it, inserted] = index_of.emplace(key, static_cast<uint32_t>(unit->size()));
    if (inserted) {
      Vec3 p{0, 0, 0};
      for (const auto& [corner, weight] : w) p = p + static_cast<double>(weight) * corners[corner];
      unit->push_back(Normalized(p));
    }
    return it->second;
  };
  for (const auto& face : faces) {
    for (uint32_t j = 0; j < n; ++j) {
      for (uint32_t i = 0; i + j < n; ++i) {
        AddTriangle(tris, vertex(face, i, j), vertex(face, i + 1, j), vertex(face, i, j + 1));
        if (i + j + 1 < n) {
          AddTriangle(tris, vertex(face, i + 1, j), vertex(face, i + 1, j + 1),
                      vertex(face, i, j + 1));
        }
      }
    }
  }
}

Status Allocate(uint32_t num_vertices, uint32_t frames, AnimatedMesh* mesh) {
  const uint64_t floats = uint64_t{num_vertices} * 3 * frames;
  if (floats > (uint64_t{1} << 28)) {
    return Status(StatusCode::kInvalidArgument,
                  "procedural animation too large: " + std::to_string(num_vertices) +
                      " vertices x " + std::to_string(frames) + " frames exceeds 2^28 coordinates");
  }
  mesh->num_vertices = num_vertices;
  mesh->num_frames = frames;
  mesh->positions.assign(static_cast<size_t>(floats), 0.0f);
  return OkStatus();
}

// ---- tube ------------------------------------------------------------------------------------
Result<AnimatedMesh> MakeTube(uint32_t segments, uint32_t frames, Rng* rng) {
  const uint32_t rings = 2 * segments;  // ring j at axial parameter s = -1 + 2 j / rings
  AnimatedMesh mesh;
  const uint32_t num_vertices = segments * (rings + 1) + 2;
  Status status = Allocate(num_vertices, frames, &mesh);
  if (!status.ok()) return status;
  // Surface detail: a few seeded waves on the radius, plus a small per-vertex jitter.
  struct Bump {
    double amplitude, around, along, phase;
  };
  std::vector<Bump> bumps(6);
  for (Bump& b : bumps) {
    b = {rng->Uniform(0.01, 0.04), static_cast<double>(rng->Integer(1, 7)), rng->Uniform(1.0, 6.0),
         rng->Uniform(0.0, 2 * kPi)};
  }
  std::vector<double> radius(size_t{segments} * (rings + 1));
  for (uint32_t j = 0; j <= rings; ++j) {
    const double s = -1.0 + 2.0 * j / rings;
    for (uint32_t i = 0; i < segments; ++i) {
      const double theta = 2 * kPi * i / segments;
      double r = 1.0;
      for (const Bump& b : bumps)
        r += b.amplitude * std::sin(b.around * theta + b.along * kPi * s + b.phase);
      r += rng->Uniform(-0.004, 0.004);
      radius[size_t{j} * segments + i] = 0.3 * r;
    }
  }
  const double bend_phase = rng->Uniform(0.0, 2 * kPi);
  const double twist_phase = rng->Uniform(0.0, 2 * kPi);
  for (uint32_t f = 0; f < frames; ++f) {
    const double t = f / kFramesPerSecond;
    const double curvature = 1.3 * std::sin(2 * kPi * t / 2.0 + bend_phase);  // per unit length
    const double twist = 1.2 * std::sin(2 * kPi * t / 3.0 + twist_phase);     // radians per unit
    // Axis point c(s), normal N(s) and binormal B = +y of a planar arc of this curvature.
    auto frame_at = [&](double s, Vec3* c, Vec3* normal) {
      const double angle = curvature * s;
      if (std::fabs(curvature) < 1e-9) {
        *c = {0.0, 0.0, s};
      } else {
        *c = {(1.0 - std::cos(angle)) / curvature, 0.0, std::sin(angle) / curvature};
      }
      *normal = {std::cos(angle), 0.0, -std::sin(angle)};
    };
    const Vec3 binormal{0.0, 1.0, 0.0};
    for (uint32_t j = 0; j <= rings; ++j) {
      const double s = -1.0 + 2.0 * j / rings;
      Vec3 c, normal;
      frame_at(s, &c, &normal);
      for (uint32_t i = 0; i < segments; ++i) {
        const double theta = 2 * kPi * i / segments + twist * s;
        const double r = radius[size_t{j} * segments + i];
        Store(&mesh, f, j * segments + i,
              c + (r * std::cos(theta)) * normal + (r * std::sin(theta)) * binormal);
      }
    }
    Vec3 c, normal;
    frame_at(-1.0, &c, &normal);
    Store(&mesh, f, num_vertices - 2, c);
    frame_at(1.0, &c, &normal);
    Store(&mesh, f, num_vertices - 1, c);
  }
  GridTriangles(0, segments, rings, segments, /*wrap_columns=*/true, &mesh.triangles);
  const uint32_t bottom = num_vertices - 2;
  const uint32_t top = num_vertices - 1;
  for (uint32_t i = 0; i < segments; ++i) {
    const uint32_t i1 = (i + 1) % segments;
    AddTriangle(&mesh.triangles, bottom, i1, i);
    AddTriangle(&mesh.triangles, top, rings * segments + i, rings * segments + i1);
  }
  return mesh;
}

// ---- cloth -----------------------------------------------------------------------------------
Result<AnimatedMesh> MakeCloth(uint32_t cells, uint32_t frames, Rng* rng) {
  const uint32_t side = cells + 1;
  AnimatedMesh mesh;
  Status status = Allocate(side * side, frames, &mesh);
  if (!status.ok()) return status;
  struct Wave {
    double amplitude, kx, ky, omega, phase;
  };
  std::vector<Wave> waves(4);
  for (Wave& w : waves) {
    w = {rng->Uniform(0.05, 0.12), rng->Uniform(2.0, 6.0), rng->Uniform(-2.0, 2.0),
         rng->Uniform(3.0, 7.0), rng->Uniform(0.0, 2 * kPi)};
  }
  for (uint32_t f = 0; f < frames; ++f) {
    const double t = f / kFramesPerSecond;
    for (uint32_t j = 0; j < side; ++j) {
      const double y = -1.0 + 2.0 * j / cells;
      for (uint32_t i = 0; i < side; ++i) {
        const double x = -1.0 + 2.0 * i / cells;
        const double u = (x + 1.0) / 2.0;  // 0 at the pinned edge x = -1
        const double reach = u * std::sqrt(u);
        double z = 0.0;
        double slope = 0.0;  // d z / d x, to pull the cloth in where it bends away
        for (const Wave& w : waves) {
          const double arg = w.kx * (x + 1.0) + w.ky * y - w.omega * t + w.phase;
          z += w.amplitude * std::sin(arg);
          slope += w.amplitude * w.kx * std::cos(arg);
        }
        z *= reach;
        const double sag = -0.15 * u * u * (1.0 - 0.3 * std::cos(2 * kPi * t / 2.5));
        Store(&mesh, f, j * side + i,
              {x - 0.05 * reach * slope * slope * u, y + sag * 0.3, z + sag});
      }
    }
  }
  GridTriangles(0, cells, cells, side, /*wrap_columns=*/false, &mesh.triangles);
  return mesh;
}

// ---- two components --------------------------------------------------------------------------
Result<AnimatedMesh> MakeTwoComponent(uint32_t resolution, uint32_t frames, Rng* rng) {
  const uint32_t around = resolution;                             // big circle of the torus
  const uint32_t tube = resolution / 2 < 3 ? 3 : resolution / 2;  // small circle
  std::vector<Vec3> sphere_unit;
  std::vector<uint32_t> sphere_tris;
  GeodesicSphere(resolution / 3 < 1 ? 1 : resolution / 3, &sphere_unit, &sphere_tris);
  const uint32_t torus_vertices = around * tube;
  AnimatedMesh mesh;
  Status status =
      Allocate(torus_vertices + static_cast<uint32_t>(sphere_unit.size()), frames, &mesh);
  if (!status.ok()) return status;
  const double spin_rate = rng->Uniform(0.6, 1.2);  // turns per second about the torus axis
  const double tumble_rate = rng->Uniform(0.1, 0.3);
  const double orbit_phase = rng->Uniform(0.0, 2 * kPi);
  const double bounce_period = rng->Uniform(0.8, 1.4);
  const double big = 0.55;
  const double small = 0.18;
  for (uint32_t f = 0; f < frames; ++f) {
    const double t = f / kFramesPerSecond;
    // Torus: spins about its own axis, which tumbles about x; its centre orbits slowly.
    const double spin = 2 * kPi * spin_rate * t;
    const double tumble = 0.6 * std::sin(2 * kPi * tumble_rate * t);
    const Vec3 centre{-1.1 + 0.15 * std::cos(2 * kPi * t / 4.0 + orbit_phase),
                      0.15 * std::sin(2 * kPi * t / 4.0 + orbit_phase), 0.0};
    for (uint32_t b = 0; b < tube; ++b) {
      const double v = 2 * kPi * b / tube;
      for (uint32_t a = 0; a < around; ++a) {
        const double u = 2 * kPi * a / around + spin;
        const Vec3 p{(big + small * std::cos(v)) * std::cos(u),
                     (big + small * std::cos(v)) * std::sin(u), small * std::sin(v)};
        const Vec3 tumbled{p.x, std::cos(tumble) * p.y - std::sin(tumble) * p.z,
                           std::sin(tumble) * p.y + std::cos(tumble) * p.z};
        Store(&mesh, f, b * around + a, centre + tumbled);
      }
    }
    // Sphere: bounces on z = -0.6 and squashes at contact, keeping its volume.
    const double phase = std::fabs(std::sin(kPi * t / bounce_period));
    const double squash = 1.0 - 0.35 * std::pow(1.0 - phase, 6.0);
    const double widen = 1.0 / std::sqrt(squash);
    const double r = 0.35;
    const Vec3 bottom{1.1, 0.0, -0.6 + 0.9 * phase};
    for (size_t k = 0; k < sphere_unit.size(); ++k) {
      const Vec3 d = sphere_unit[k];
      Store(&mesh, f, torus_vertices + static_cast<uint32_t>(k),
            bottom + Vec3{r * widen * d.x, r * widen * d.y, r * squash * (d.z + 1.0)});
    }
  }
  GridTriangles(0, around, tube - 1, around, /*wrap_columns=*/true, &mesh.triangles);
  // Close the small circle: last row b = tube - 1 to row 0.
  for (uint32_t a = 0; a < around; ++a) {
    const uint32_t a1 = (a + 1) % around;
    const uint32_t v00 = (tube - 1) * around + a;
    const uint32_t v10 = (tube - 1) * around + a1;
    AddTriangle(&mesh.triangles, v00, v10, a1);
    AddTriangle(&mesh.triangles, v00, a1, a);
  }
  for (uint32_t index : sphere_tris) mesh.triangles.push_back(torus_vertices + index);
  return mesh;
}

// ---- breathing sphere ------------------------------------------------------------------------
Result<AnimatedMesh> MakeSphere(uint32_t frequency, uint32_t frames, Rng* rng) {
  std::vector<Vec3> unit;
  AnimatedMesh mesh;
  GeodesicSphere(frequency, &unit, &mesh.triangles);
  Status status = Allocate(static_cast<uint32_t>(unit.size()), frames, &mesh);
  if (!status.ok()) return status;
  // Lobes: zero-mean quadrupoles (d . a)^2 - 1/3 along seeded axes, each pulsing.
  struct Lobe {
    Vec3 axis;
    double amplitude, omega, phase;
  };
  std::vector<Lobe> lobes(3);
  for (Lobe& lobe : lobes) {
    const Vec3 axis{rng->Uniform(-1, 1), rng->Uniform(-1, 1), rng->Uniform(-1, 1) + 0.01};
    lobe = {Normalized(axis), rng->Uniform(0.05, 0.12), rng->Uniform(2.0, 5.0),
            rng->Uniform(0.0, 2 * kPi)};
  }
  const double breath_period = rng->Uniform(1.5, 2.5);
  for (uint32_t f = 0; f < frames; ++f) {
    const double t = f / kFramesPerSecond;
    const double breath = 1.0 + 0.15 * std::sin(2 * kPi * t / breath_period);
    for (size_t k = 0; k < unit.size(); ++k) {
      const Vec3 d = unit[k];
      double r = breath;
      for (const Lobe& lobe : lobes) {
        const double c = Dot(d, lobe.axis);
        r += lobe.amplitude * (c * c - 1.0 / 3.0) * std::sin(lobe.omega * t + lobe.phase);
      }
      Store(&mesh, f, static_cast<uint32_t>(k), r * d);
    }
  }
  return mesh;
}

struct KindInfo {
  ProceduralKind kind;
  const char* name;
  uint32_t default_resolution;
  uint32_t max_resolution;
};
constexpr KindInfo kKinds[] = {
    {ProceduralKind::kTube, "tube", 24, 2048},
    {ProceduralKind::kCloth, "cloth", 32, 2048},
    {ProceduralKind::kTwoComponent, "two-component", 24, 2048},
    {ProceduralKind::kSphere, "sphere", 8, 512},
};

const KindInfo* FindKind(ProceduralKind kind) {
  for (const KindInfo& info : kKinds) {
    if (info.kind == kind) return &info;
  }
  return nullptr;
}

}  // namespace
}  // namespace ddc::mesh

namespace ddc {

const char* ProceduralKindName(ProceduralKind kind) {
  const mesh::KindInfo* info = mesh::FindKind(kind);
  return info != nullptr ? info->name : "unknown";
}

Result<ProceduralKind> ParseProceduralKind(const std::string& name) {
  for (const mesh::KindInfo& info : mesh::kKinds) {
    if (name == info.name) return info.kind;
  }
  return Status(
      StatusCode::kInvalidArgument,
      "unknown procedural kind '" + name + "' (expected tube, cloth, two-component or sphere)");
}

Result<AnimatedMesh> MakeProceduralAnimation(ProceduralKind kind,
                                             const ProceduralOptions& options) {
  const mesh::KindInfo* info = mesh::FindKind(kind);
  if (info == nullptr) return Status(StatusCode::kInvalidArgument, "unknown procedural kind");
  if (options.frames == 0 || options.frames > 100000) {
    return Status(StatusCode::kInvalidArgument,
                  "frames must be in 1..100000, got " + std::to_string(options.frames));
  }
  const uint32_t resolution =
      options.resolution == 0 ? info->default_resolution : options.resolution;
  if (resolution < 3 || resolution > info->max_resolution) {
    return Status(StatusCode::kInvalidArgument,
                  std::string(info->name) + " resolution must be in 3.." +
                      std::to_string(info->max_resolution) + ", got " + std::to_string(resolution));
  }
  // Vertex count before building anything, so oversized requests fail fast.
  const uint64_t r = resolution;
  uint64_t num_vertices = 0;
  switch (kind) {
    case ProceduralKind::kTube:
      num_vertices = r * (2 * r + 1) + 2;
      break;
    case ProceduralKind::kCloth:
      num_vertices = (r + 1) * (r + 1);
      break;
    case ProceduralKind::kTwoComponent: {
      const uint64_t frequency = std::max<uint64_t>(1, r / 3);
      num_vertices = r * std::max<uint64_t>(3, r / 2) + 10 * frequency * frequency + 2;
      break;
    }
    case ProceduralKind::kSphere:
      num_vertices = 10 * r * r + 2;
      break;
  }
  if (num_vertices * 3 * options.frames > (uint64_t{1} << 28)) {
    return Status(StatusCode::kInvalidArgument,
                  "procedural animation too large: " + std::to_string(num_vertices) +
                      " vertices x " + std::to_string(options.frames) +
                      " frames exceeds 2^28 coordinates");
  }
  mesh::Rng rng(options.seed);
  try {
    switch (kind) {
      case ProceduralKind::kTube:
        return mesh::MakeTube(resolution, options.frames, &rng);
      case ProceduralKind::kCloth:
        return mesh::MakeCloth(resolution, options.frames, &rng);
      case ProceduralKind::kTwoComponent:
        return mesh::MakeTwoComponent(resolution, options.frames, &rng);
      case ProceduralKind::kSphere:
        return mesh::MakeSphere(resolution, options.frames, &rng);
    }
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory building a procedural animation");
  }
  return Status(StatusCode::kInternal, "unhandled procedural kind");
}

}  // namespace ddc
