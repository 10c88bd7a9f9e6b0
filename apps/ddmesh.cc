// SPDX-License-Identifier: Apache-2.0
// ddmesh: Laplacian mesh processing from the command line (ddcodec/processing.h), with any
// of the library's Laplacians (--laplacian KIND, DD fitted on the mesh or on given frames).
//   ddmesh curvature INPUT -o OUT.ply|OUT.csv   per-vertex signed mean curvature
//   ddmesh smooth    INPUT -o OUT               iterative / Taubin / implicit; a folder of
//                                               frames is smoothed with one shared operator
//   ddmesh param     INPUT -o OUT               barycentric map of a disk to the unit circle
//   ddmesh edit      INPUT -o OUT --handles ... Laplacian surface editing
//   ddmesh morph     SOURCE TARGET -o OUT       delta-coordinate morphing
//   ddmesh lsmesh    INPUT -o OUT               least-squares mesh from control points
// INPUT is one mesh file (.obj, .ply, .off) or a folder of frames (then --frame picks one,
// except for smooth, which processes every frame). Output files take their format from the
// extension unless --format says otherwise. Run "ddmesh SUBCOMMAND --help" for examples.
// Exit status: 0 on success, 1 on any error (message on stderr), CLI11's codes for bad usage.
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/processing.h"

namespace {

using ddc::Result;
using ddc::Status;
using ddc::StatusCode;

Status Invalid(const std::string& message) { return Status(StatusCode::kInvalidArgument, message); }

bool IsRegularFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
bool IsDirectory(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
std::string Extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return Lower(path.substr(dot + 1));
}

// Options every subcommand shares.
struct Common {
  std::string laplacian = "";
  double dd_ridge = 1e-4;
  std::string dd_frames;  // folder (or file) whose frames train the DD fit
  uint32_t frame = 0;
  std::string format;  // output format; empty = from the extension
  bool force = false;
};

void AddCommon(CLI::App* sub, Common* c, const char* default_kind) {
  c->laplacian = default_kind;
  sub->add_option("--laplacian", c->laplacian,
                  ddc::LaplacianKindNames(ddc::IsProcessingLaplacian) +
                      " (also dd-symmetric, dd-asymmetric: older names of dd, dd-asym)")
      ->capture_default_str();
  sub->add_option("--dd-ridge", c->dd_ridge, "DD fit ridge toward 1/deg weights (0 = thesis DD)")
      ->capture_default_str();
  sub->add_option("--dd-frames", c->dd_frames,
                  "folder of frames (same mesh) to fit the DD operator on instead of the input");
  sub->add_option("--frame", c->frame, "frame of a folder INPUT to process")->capture_default_str();
  sub->add_option("--format", c->format,
                  "output format: obj, ply, ply-ascii, ply-be, off (default: from extension)");
  sub->add_flag("--force", c->force, "replace an existing output");
}

Result<ddc::AnimatedMesh> ReadInput(const std::string& path) {
  Result<ddc::AnimationReadResult> read =
      IsRegularFile(path) ? ddc::ReadMeshFile(path) : ddc::ReadAnimationFolder(path);
  if (!read.ok()) return read.status();
  return std::move(read.value().animation);
}

Result<ddc::TriangleMesh> ReadFrame(const std::string& path, uint32_t frame) {
  Result<ddc::AnimatedMesh> animation = ReadInput(path);
  if (!animation.ok()) return animation.status();
  if (frame >= animation.value().num_frames) {
    return Invalid(path + ": frame " + std::to_string(frame) + " out of range (" +
                   std::to_string(animation.value().num_frames) + " frames)");
  }
  return ddc::MeshFromFrame(animation.value(), frame);
}

Result<ddc::LaplacianOptions> MakeLaplacian(const Common& c, uint32_t num_vertices) {
  ddc::LaplacianOptions options;
  Result<ddc::LaplacianKind> kind =
      ddc::ParseLaplacianKind(c.laplacian, ddc::IsProcessingLaplacian);
  if (!kind.ok()) return kind.status();
  options.kind = kind.value();
  options.dd_ridge = c.dd_ridge;
  if (!c.dd_frames.empty()) {
    Result<ddc::AnimatedMesh> frames = ReadInput(c.dd_frames);
    if (!frames.ok()) return frames.status();
    if (frames.value().num_vertices != num_vertices) {
      return Invalid("--dd-frames " + c.dd_frames + " has " +
                     std::to_string(frames.value().num_vertices) + " vertices, the input " +
                     std::to_string(num_vertices));
    }
    options.dd_training_frames.assign(frames.value().positions.begin(),
                                      frames.value().positions.end());
  }
  return options;
}

Result<ddc::MeshFormat> OutputFormat(const Common& c, const std::string& path) {
  if (!c.format.empty()) return ddc::ParseMeshFormat(c.format);
  const std::string ext = Extension(path);
  if (ext == "obj") return ddc::MeshFormat::kObj;
  if (ext == "off") return ddc::MeshFormat::kOff;
  if (ext == "ply") return ddc::MeshFormat::kPlyBinaryLittleEndian;
  return Invalid("cannot tell the output format of \"" + path +
                 "\" from its extension: use .obj, .ply, .off or --format");
}

Status WriteMesh(const ddc::TriangleMesh& mesh, const std::string& path, const Common& c,
                 const std::vector<float>& scalars = {}, const std::string& name = "quality") {
  Result<ddc::MeshFormat> format = OutputFormat(c, path);
  if (!format.ok()) return format.status();
  return ddc::WriteMeshFile(ddc::AnimationFromMesh(mesh), 0, path, format.value(), c.force, scalars,
                            name);
}

// "vertex,<name>" then one line per vertex; refuses to replace a file without --force.
Status WriteCsv(const std::string& path, const std::string& header,
                const std::vector<std::vector<double>>& columns, bool force) {
  if (!force && (IsRegularFile(path) || IsDirectory(path))) {
    return Status(StatusCode::kIoError, path + " exists (use --force to replace it)");
  }
  std::ofstream out(path);
  if (!out) return Status(StatusCode::kIoError, "cannot create " + path);
  out << "vertex," << header << "\n";
  out.precision(17);
  const size_t rows = columns.empty() ? 0 : columns[0].size();
  for (size_t r = 0; r < rows; ++r) {
    out << r;
    for (const auto& column : columns) out << ',' << column[r];
    out << '\n';
  }
  out.close();
  if (!out) return Status(StatusCode::kIoError, "cannot write " + path);
  return ddc::OkStatus();
}

// "3,7,10-20" -> {3, 7, 10, ..., 20}.
Result<std::vector<uint32_t>> ParseIndexList(const std::string& text, const char* what) {
  std::vector<uint32_t> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const size_t dash = item.find('-');
    try {
      size_t used = 0;
      if (dash == std::string::npos) {
        const unsigned long v = std::stoul(item, &used);
        if (used != item.size() || v > UINT32_MAX) throw std::invalid_argument(item);
        out.push_back(static_cast<uint32_t>(v));
      } else {
        size_t used2 = 0;
        const std::string a = item.substr(0, dash), b = item.substr(dash + 1);
        const unsigned long lo = std::stoul(a, &used), hi = std::stoul(b, &used2);
        if (used != a.size() || used2 != b.size() || lo > hi || hi > UINT32_MAX ||
            hi - lo > (1u << 28)) {
          throw std::invalid_argument(item);
        }
        for (unsigned long v = lo; v <= hi; ++v) out.push_back(static_cast<uint32_t>(v));
      }
    } catch (const std::exception&) {
      return Invalid(std::string(what) + ": \"" + item + "\" is not an index or a range a-b");
    }
  }
  return out;
}

// "dx,dy,dz" -> three doubles.
Result<std::vector<double>> ParseVector(const std::string& text, const char* what) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(out.back())) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      return Invalid(std::string(what) + ": \"" + item + "\" is not a number");
    }
  }
  if (out.size() != 3) return Invalid(std::string(what) + " needs three numbers x,y,z");
  return out;
}

// Lines "index,x,y,z" (a first line that does not start with a digit is a header).
Status ReadHandleFile(const std::string& path, std::vector<uint32_t>* ids,
                      std::vector<double>* positions) {
  std::ifstream in(path);
  if (!in) return Status(StatusCode::kIoError, "cannot open " + path);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (number == 1 && !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    long long id = -1;
    double x, y, z;
    std::string rest;
    if (!(fields >> id >> x >> y >> z) || (fields >> rest) || id < 0 || id > UINT32_MAX ||
        !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      return Invalid(path + ":" + std::to_string(number) + ": expected \"index,x,y,z\"");
    }
    ids->push_back(static_cast<uint32_t>(id));
    positions->insert(positions->end(), {x, y, z});
  }
  return ddc::OkStatus();
}

// Per-vertex values from a CSV written by "ddmesh curvature" or any "vertex,value" file.
Result<std::vector<double>> ReadValueFile(const std::string& path, uint32_t num_vertices) {
  std::ifstream in(path);
  if (!in) return Status(StatusCode::kIoError, "cannot open " + path);
  std::vector<double> values(num_vertices, 0.0);
  std::vector<char> seen(num_vertices, 0);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (number == 1 && !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    long long id = -1;
    double value;
    if (!(fields >> id >> value) || id < 0 || id >= num_vertices || !std::isfinite(value)) {
      return Invalid(path + ":" + std::to_string(number) + ": expected \"vertex,value\" with " +
                     "vertex < " + std::to_string(num_vertices));
    }
    values[static_cast<size_t>(id)] = value;
    seen[static_cast<size_t>(id)] = 1;
  }
  for (uint32_t v = 0; v < num_vertices; ++v) {
    if (!seen[v]) return Invalid(path + ": no value for vertex " + std::to_string(v));
  }
  return values;
}

void PrintShapeDifference(const ddc::TriangleMesh& before, const ddc::TriangleMesh& after,
                          const char* what = "input") {
  const Result<ddc::ShapeDifference> d = ddc::CompareShapes(before, after);
  if (!d.ok()) return;
  std::printf(
      "  vs %s: mean angle diff %.6g rad, max %.6g rad, mean rel. area diff %.6g, "
      "RMS distance %.6g of the bbox diagonal\n",
      what, d.value().mean_angle_difference, d.value().max_angle_difference,
      d.value().mean_relative_area_difference, d.value().rms_distance);
}

int Fail(const Status& status) {
  std::fprintf(stderr, "ddmesh: error: %s\n", status.ToString().c_str());
  return 1;
}

#define DDMESH_TRY(lhs, expr)                                 \
  auto lhs##_result = (expr);                                 \
  if (!lhs##_result.ok()) return Fail(lhs##_result.status()); \
  auto lhs = std::move(lhs##_result).value()

// ---------------------------------------------------------------------------------------

struct CurvatureArgs {
  Common common;
  std::string input, output, name = "mean_curvature";
};
int RunCurvature(const CurvatureArgs& a) {
  DDMESH_TRY(mesh, ReadFrame(a.input, a.common.frame));
  DDMESH_TRY(laplacian, MakeLaplacian(a.common, mesh.num_vertices));
  DDMESH_TRY(h, ddc::EstimateMeanCurvature(mesh, laplacian));
  double lo = h[0], hi = h[0], sum = 0.0;
  for (double v : h) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
  }
  Status written;
  if (Extension(a.output) == "csv") {
    written = WriteCsv(a.output, a.name, {h}, a.common.force);
  } else {
    std::vector<float> scalars(h.begin(), h.end());
    Result<ddc::MeshFormat> format = OutputFormat(a.common, a.output);
    if (!format.ok()) return Fail(format.status());
    if (format.value() == ddc::MeshFormat::kObj || format.value() == ddc::MeshFormat::kOff) {
      return Fail(Invalid("curvature output must be .ply (a vertex property) or .csv"));
    }
    written = WriteMesh(mesh, a.output, a.common, scalars, a.name);
  }
  if (!written.ok()) return Fail(written);
  std::printf("mean curvature (%s): %u vertices, min %.6g, mean %.6g, max %.6g -> %s\n",
              a.common.laplacian.c_str(), mesh.num_vertices, lo, sum / h.size(), hi,
              a.output.c_str());
  return 0;
}

struct SmoothArgs {
  Common common;
  std::string input, output, method = "taubin";
  ddc::SmoothingOptions options;
  bool no_rescale = false;
};
int RunSmooth(SmoothArgs a) {
  DDMESH_TRY(method, ddc::ParseSmoothingMethod(a.method));
  a.options.method = method;
  a.options.rescale = !a.no_rescale;
  DDMESH_TRY(animation, ReadInput(a.input));
  DDMESH_TRY(laplacian, MakeLaplacian(a.common, animation.num_vertices));
  a.options.laplacian = laplacian;
  if (IsDirectory(a.input)) {  // dynamic mesh: every frame, one shared operator
    DDMESH_TRY(smoothed, ddc::SmoothAnimation(animation, a.options));
    Result<ddc::MeshFormat> format = a.common.format.empty()
                                         ? ddc::ParseMeshFormat("ply")
                                         : ddc::ParseMeshFormat(a.common.format);
    if (!format.ok()) return Fail(format.status());
    ddc::WriteOptions write_options;
    write_options.overwrite = a.common.force;
    const Status written =
        ddc::WriteAnimationFolder(smoothed, a.output, format.value(), write_options);
    if (!written.ok()) return Fail(written);
    std::printf("smoothed %u frames (%s, %s, %u iterations, one shared operator) -> %s\n",
                animation.num_frames, a.method.c_str(), a.common.laplacian.c_str(),
                a.options.iterations, a.output.c_str());
    return 0;
  }
  const ddc::TriangleMesh mesh = ddc::MeshFromFrame(animation, 0);
  DDMESH_TRY(smoothed, ddc::SmoothMesh(mesh, a.options));
  const Status written = WriteMesh(smoothed, a.output, a.common);
  if (!written.ok()) return Fail(written);
  std::printf("smoothed (%s, %s, %u iterations) -> %s\n", a.method.c_str(),
              a.common.laplacian.c_str(), a.options.iterations, a.output.c_str());
  PrintShapeDifference(mesh, smoothed);
  return 0;
}

struct ParamArgs {
  Common common;
  std::string input, output, uv_csv;
};
int RunParam(const ParamArgs& a) {
  DDMESH_TRY(mesh, ReadFrame(a.input, a.common.frame));
  DDMESH_TRY(laplacian, MakeLaplacian(a.common, mesh.num_vertices));
  DDMESH_TRY(p, ddc::ParameterizeDisk(mesh, laplacian));
  ddc::TriangleMesh flat = mesh;
  for (uint32_t v = 0; v < mesh.num_vertices; ++v) {
    flat.positions[3 * v] = p.uv[2 * v];
    flat.positions[3 * v + 1] = p.uv[2 * v + 1];
    flat.positions[3 * v + 2] = 0.0;
  }
  const Status written = WriteMesh(flat, a.output, a.common);
  if (!written.ok()) return Fail(written);
  if (!a.uv_csv.empty()) {
    std::vector<double> u(mesh.num_vertices), v(mesh.num_vertices);
    for (uint32_t i = 0; i < mesh.num_vertices; ++i) {
      u[i] = p.uv[2 * i];
      v[i] = p.uv[2 * i + 1];
    }
    const Status csv = WriteCsv(a.uv_csv, "u,v", {u, v}, a.common.force);
    if (!csv.ok()) return Fail(csv);
  }
  std::printf(
      "parameterized (%s): %zu boundary vertices, %u flipped triangles; angle "
      "distortion sum %.6g, max %.6g, mean %.6g rad -> %s\n",
      a.common.laplacian.c_str(), p.boundary_loop.size(), p.flipped_triangles,
      p.angle_distortion.sum, p.angle_distortion.max, p.angle_distortion.mean, a.output.c_str());
  return 0;
}

struct EditArgs {
  Common common;
  std::string input, output, handles, translate, handle_file, fixed, soft;
  double handle_weight = 0.0, soft_weight = 1.0;
};
int RunEdit(const EditArgs& a) {
  DDMESH_TRY(mesh, ReadFrame(a.input, a.common.frame));
  DDMESH_TRY(laplacian, MakeLaplacian(a.common, mesh.num_vertices));
  ddc::EditOptions o;
  o.laplacian = laplacian;
  o.handle_weight = a.handle_weight;
  o.soft_anchor_weight = a.soft_weight;
  if (!a.handles.empty()) {
    DDMESH_TRY(ids, ParseIndexList(a.handles, "--handles"));
    std::vector<double> move = {0.0, 0.0, 0.0};
    if (!a.translate.empty()) {
      DDMESH_TRY(t, ParseVector(a.translate, "--translate"));
      move = t;
    }
    for (uint32_t v : ids) {
      if (v >= mesh.num_vertices) {
        return Fail(Invalid("--handles: vertex " + std::to_string(v) + " out of range (" +
                            std::to_string(mesh.num_vertices) + " vertices)"));
      }
      o.handles.push_back(v);
      for (int k = 0; k < 3; ++k) o.handle_positions.push_back(mesh.positions[3 * v + k] + move[k]);
    }
  } else if (!a.translate.empty()) {
    return Fail(Invalid("--translate needs --handles"));
  }
  if (!a.handle_file.empty()) {
    const Status read = ReadHandleFile(a.handle_file, &o.handles, &o.handle_positions);
    if (!read.ok()) return Fail(read);
  }
  if (!a.fixed.empty()) {
    DDMESH_TRY(ids, ParseIndexList(a.fixed, "--fixed"));
    o.fixed = ids;
  }
  if (!a.soft.empty()) {
    DDMESH_TRY(ids, ParseIndexList(a.soft, "--soft"));
    o.soft_anchors = ids;
  }
  if (o.handles.empty()) return Fail(Invalid("edit needs --handles or --handle-file"));
  DDMESH_TRY(edited, ddc::EditMesh(mesh, o));
  const Status written = WriteMesh(edited, a.output, a.common);
  if (!written.ok()) return Fail(written);
  std::printf("edited (%s): %zu handles, %zu fixed, %zu soft anchors -> %s\n",
              a.common.laplacian.c_str(), o.handles.size(), o.fixed.size(), o.soft_anchors.size(),
              a.output.c_str());
  PrintShapeDifference(mesh, edited);
  return 0;
}

struct MorphArgs {
  Common common;
  std::string source, target, output, interpolation = "rotation", anchors, vertex_t;
  double t = 0.5, anchor_weight = 1.0;
  uint32_t num_anchors = 8, frames = 0;
};
int RunMorph(const MorphArgs& a) {
  DDMESH_TRY(source, ReadFrame(a.source, a.common.frame));
  DDMESH_TRY(target, ReadFrame(a.target, a.common.frame));
  DDMESH_TRY(laplacian, MakeLaplacian(a.common, source.num_vertices));
  DDMESH_TRY(interpolation, ddc::ParseDeltaInterpolation(a.interpolation));
  ddc::MorphOptions o;
  o.laplacian = laplacian;
  o.interpolation = interpolation;
  o.num_anchors = a.num_anchors;
  o.anchor_weight = a.anchor_weight;
  if (!a.anchors.empty()) {
    DDMESH_TRY(ids, ParseIndexList(a.anchors, "--anchors"));
    o.anchors = ids;
  }
  if (!a.vertex_t.empty()) {
    DDMESH_TRY(values, ReadValueFile(a.vertex_t, source.num_vertices));
    o.vertex_t = values;
  }
  if (a.frames == 0) {
    DDMESH_TRY(morphed, ddc::Morph(source, target, a.t, o));
    const Status written = WriteMesh(morphed, a.output, a.common);
    if (!written.ok()) return Fail(written);
    std::printf("morphed (%s, %s) at t = %g -> %s\n", a.common.laplacian.c_str(),
                a.interpolation.c_str(), a.t, a.output.c_str());
    PrintShapeDifference(source, morphed, "source");
    PrintShapeDifference(target, morphed, "target");
    return 0;
  }
  if (a.frames < 2 || !o.vertex_t.empty()) {
    return Fail(Invalid("--frames needs at least 2 frames and no --vertex-t"));
  }
  ddc::AnimatedMesh animation;
  animation.num_vertices = source.num_vertices;
  animation.triangles = source.triangles;
  for (uint32_t f = 0; f < a.frames; ++f) {
    const double t = static_cast<double>(f) / (a.frames - 1);
    DDMESH_TRY(morphed, ddc::Morph(source, target, t, o));
    const ddc::AnimatedMesh one = ddc::AnimationFromMesh(morphed);
    animation.positions.insert(animation.positions.end(), one.positions.begin(),
                               one.positions.end());
    ++animation.num_frames;
  }
  Result<ddc::MeshFormat> format =
      ddc::ParseMeshFormat(a.common.format.empty() ? std::string("ply") : a.common.format);
  if (!format.ok()) return Fail(format.status());
  ddc::WriteOptions write_options;
  write_options.overwrite = a.common.force;
  const Status written =
      ddc::WriteAnimationFolder(animation, a.output, format.value(), write_options);
  if (!written.ok()) return Fail(written);
  std::printf("morphed (%s, %s): %u frames, t = 0 .. 1 -> %s\n", a.common.laplacian.c_str(),
              a.interpolation.c_str(), a.frames, a.output.c_str());
  return 0;
}

struct LsMeshArgs {
  Common common;
  std::string input, output, control_list;
  uint32_t controls = 0;
  double weight = 1.0;
};
int RunLsMesh(const LsMeshArgs& a) {
  DDMESH_TRY(mesh, ReadFrame(a.input, a.common.frame));
  DDMESH_TRY(laplacian, MakeLaplacian(a.common, mesh.num_vertices));
  ddc::LsMeshOptions o;
  o.laplacian = laplacian;
  if (!a.control_list.empty()) {
    DDMESH_TRY(ids, ParseIndexList(a.control_list, "--control-list"));
    o.controls = ids;
  } else {
    const uint32_t count = a.controls > 0 ? a.controls : std::max(1u, mesh.num_vertices / 20);
    DDMESH_TRY(ids, ddc::FarthestPointSamples(mesh, count));
    o.controls = ids;
  }
  o.control_weights.assign(o.controls.size(), a.weight);
  DDMESH_TRY(ls, ddc::LeastSquaresMesh(mesh, o));
  const Status written = WriteMesh(ls, a.output, a.common);
  if (!written.ok()) return Fail(written);
  std::printf("least-squares mesh (%s): %zu control points -> %s\n", a.common.laplacian.c_str(),
              o.controls.size(), a.output.c_str());
  PrintShapeDifference(mesh, ls);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit must fail the write (EFBIG: an error, the temporary removed), not end
  // the process by SIGXFSZ with the temporary left behind (as the ddtools, apps/cli/signals.cc).
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "Laplacian mesh processing with the thesis's Laplacians (kirchhoff, tutte, cotan, "
      "cotan-area, sym-cotan, mean-value, dd, dd-asym).\n"
      "INPUT: a mesh file (.obj/.ply/.off) or a folder of frames.\n"
      "Examples:\n"
      "  ddmesh curvature bunny.obj -o h.ply --laplacian cotan-area\n"
      "  ddmesh curvature frames/ --frame 10 -o h.csv\n"
      "  ddmesh smooth noisy.ply -o smooth.ply --method implicit --lambda 1 --dt 2\n"
      "  ddmesh smooth frames/ -o smoothed/ --laplacian dd     (one operator, DD fitted on all "
      "frames)\n"
      "  ddmesh param patch.obj -o flat.obj --laplacian mean-value --uv uv.csv\n"
      "  ddmesh edit arm.obj -o bent.obj --handles 10-20 --translate 0,0.3,0 --fixed 0-5\n"
      "  ddmesh morph a.obj b.obj -o mid.obj --t 0.5 --interpolation rotation\n"
      "  ddmesh lsmesh horse.obj -o ls.obj --controls 400 --laplacian tutte"};
  app.require_subcommand(1);

  CurvatureArgs curvature;
  CLI::App* c =
      app.add_subcommand("curvature", "per-vertex signed mean curvature (PLY property or CSV)");
  c->footer(
      "Examples:\n  ddmesh curvature sphere.obj -o h.ply --laplacian cotan-area\n"
      "  ddmesh curvature frames/ --frame 3 -o h.csv --laplacian dd --dd-frames frames/");
  c->add_option("INPUT", curvature.input, "mesh file or folder of frames")->required();
  c->add_option("-o,--output", curvature.output, ".ply (vertex property) or .csv")->required();
  c->add_option("--name", curvature.name, "PLY property / CSV column name")->capture_default_str();
  AddCommon(c, &curvature.common, "cotan-area");

  SmoothArgs smooth;
  CLI::App* s =
      app.add_subcommand("smooth", "iterative, Taubin or implicit smoothing; folders: all frames");
  s->footer(
      "Examples:\n  ddmesh smooth noisy.obj -o out.obj --method taubin --iterations 20\n"
      "  ddmesh smooth noisy.obj -o out.obj --method implicit --laplacian cotan-area --dt 1e-3\n"
      "  ddmesh smooth frames/ -o smoothed/ --laplacian dd --format obj");
  s->add_option("INPUT", smooth.input, "mesh file, or folder of frames (smoothed together)")
      ->required();
  s->add_option("-o,--output", smooth.output, "mesh file (file input) or folder (folder input)")
      ->required();
  s->add_option("--method", smooth.method, "iterative, taubin or implicit")->capture_default_str();
  s->add_option("--lambda", smooth.options.lambda,
                "step (divided by mean |L_ii| unless --no-rescale)")
      ->capture_default_str();
  s->add_option("--mu", smooth.options.mu, "Taubin's negative step")->capture_default_str();
  s->add_option("--iterations", smooth.options.iterations, "steps")->capture_default_str();
  s->add_option("--dt", smooth.options.time_step, "implicit time step")->capture_default_str();
  s->add_flag("--no-rescale", smooth.no_rescale, "use lambda and mu as given for every kind");
  AddCommon(s, &smooth.common, "tutte");

  ParamArgs param;
  CLI::App* p = app.add_subcommand("param", "barycentric map of a disk onto the unit circle");
  p->footer(
      "Examples:\n  ddmesh param patch.obj -o flat.obj --laplacian mean-value\n"
      "  ddmesh param patch.ply -o flat.ply --laplacian tutte --uv uv.csv");
  p->add_option("INPUT", param.input, "disk-topology mesh")->required();
  p->add_option("-o,--output", param.output, "the planar mesh (u, v, 0)")->required();
  p->add_option("--uv", param.uv_csv, "also write vertex,u,v to this CSV");
  AddCommon(p, &param.common, "mean-value");

  EditArgs edit;
  CLI::App* e = app.add_subcommand("edit", "Laplacian surface editing (least squares)");
  e->footer(
      "Vertex lists: comma-separated indices and ranges, e.g. 0-14,20.\n"
      "Examples:\n  ddmesh edit in.obj -o out.obj --handles 100,101 --translate 0,0,0.5 --fixed "
      "0-14\n"
      "  ddmesh edit in.obj -o out.obj --handle-file targets.csv --soft 300-320 --laplacian cotan");
  e->add_option("INPUT", edit.input, "mesh")->required();
  e->add_option("-o,--output", edit.output, "edited mesh")->required();
  e->add_option("--handles", edit.handles, "handle vertices (moved by --translate)");
  e->add_option("--translate", edit.translate, "dx,dy,dz added to every --handles vertex");
  e->add_option("--handle-file", edit.handle_file,
                "CSV lines index,x,y,z: absolute handle targets");
  e->add_option("--handle-weight", edit.handle_weight, "0 = hard handles; > 0 soft (relative)")
      ->capture_default_str();
  e->add_option("--fixed", edit.fixed, "vertices held exactly");
  e->add_option("--soft", edit.soft, "soft anchors pulled toward their input positions");
  e->add_option("--soft-weight", edit.soft_weight, "soft anchor weight (relative)")
      ->capture_default_str();
  AddCommon(e, &edit.common, "cotan");

  MorphArgs morph;
  CLI::App* m = app.add_subcommand("morph", "delta-coordinate morphing between two meshes");
  m->footer(
      "Examples:\n  ddmesh morph a.obj b.obj -o mid.obj --t 0.5\n"
      "  ddmesh morph a.obj b.obj -o seq/ --frames 30 --interpolation linear --laplacian dd\n"
      "  ddmesh morph a.obj b.obj -o part.obj --vertex-t t.csv   (vertex,t lines)");
  m->add_option("SOURCE", morph.source, "mesh at t = 0")->required();
  m->add_option("TARGET", morph.target, "mesh at t = 1 (same connectivity)")->required();
  m->add_option("-o,--output", morph.output, "mesh file, or folder with --frames")->required();
  m->add_option("--t", morph.t, "morph parameter in [0, 1]")->capture_default_str();
  m->add_option("--frames", morph.frames, "write this many frames t = 0 .. 1 into a folder");
  m->add_option("--interpolation", morph.interpolation, "linear or rotation")
      ->capture_default_str();
  m->add_option("--anchors", morph.anchors, "anchor vertices (default: farthest-point samples)");
  m->add_option("--num-anchors", morph.num_anchors, "automatic anchor count")
      ->capture_default_str();
  m->add_option("--anchor-weight", morph.anchor_weight, "anchor weight (relative)")
      ->capture_default_str();
  m->add_option("--vertex-t", morph.vertex_t, "CSV vertex,t: partial morph with per-vertex t");
  AddCommon(m, &morph.common, "tutte");

  LsMeshArgs lsmesh;
  CLI::App* l = app.add_subcommand("lsmesh", "least-squares mesh from control points");
  l->footer(
      "Examples:\n  ddmesh lsmesh in.obj -o ls.obj --controls 200\n"
      "  ddmesh lsmesh in.obj -o ls.obj --control-list 0,10,20-30 --laplacian cotan");
  l->add_option("INPUT", lsmesh.input, "reference mesh (connectivity, control positions)")
      ->required();
  l->add_option("-o,--output", lsmesh.output, "least-squares mesh")->required();
  l->add_option("--controls", lsmesh.controls, "farthest-point control count (default V/20)");
  l->add_option("--control-list", lsmesh.control_list, "explicit control vertices");
  l->add_option("--weight", lsmesh.weight, "control weight (relative)")->capture_default_str();
  AddCommon(l, &lsmesh.common, "tutte");

  CLI11_PARSE(app, argc, argv);
  if (c->parsed()) return RunCurvature(curvature);
  if (s->parsed()) return RunSmooth(smooth);
  if (p->parsed()) return RunParam(param);
  if (e->parsed()) return RunEdit(edit);
  if (m->parsed()) return RunMorph(morph);
  if (l->parsed()) return RunLsMesh(lsmesh);
  return 1;
}
