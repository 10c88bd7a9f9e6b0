// SPDX-License-Identifier: Apache-2.0
// Animations from and to files (ddcodec/animation_io.h) and the procedural ones
// (ddcodec/procedural.h), as numpy arrays.
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "arrays.h"
#include "attributes_dict.h"
#include "bindings.h"
#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"
#include "report_dicts.h"
#include "status_error.h"

namespace py = pybind11;

namespace ddc::python {
namespace {

py::tuple AnimationTuple(AnimatedMesh&& mesh) {
  py::array faces = FacesToArray(mesh.triangles);
  const uint32_t frames = mesh.num_frames;
  const uint32_t vertices = mesh.num_vertices;
  return py::make_tuple(PositionsToArray(std::move(mesh.positions), frames, vertices), faces,
                        mesh.frame_names, mesh.frame_times);
}

// (positions, faces, frame_names, report, frame_times, attributes) of a reader's result; the
// report holds, for the scene readers, the welding map as an int array.
py::tuple ReadResultTuple(Result<AnimationReadResult>&& read) {
  AnimationReadResult result = ValueOrThrow(std::move(read));
  py::dict report = MeshReportDict(result.report);
  py::dict attributes = AttributesDict(std::move(result.animation.attributes));
  if (!result.welded_vertex_of_input.empty()) {
    const auto n = static_cast<py::ssize_t>(result.welded_vertex_of_input.size());
    report["welded_vertex_of_input"] = OwningArray(std::move(result.welded_vertex_of_input), {n});
  }
  py::tuple animation = AnimationTuple(std::move(result.animation));
  return py::make_tuple(animation[0], animation[1], animation[2], report, animation[3], attributes);
}

// A folder of frames, or one mesh file as a one-frame animation.
py::tuple ReadAnimationPath(const std::string& path, unsigned threads) {
  Result<AnimationReadResult> read = [&] {
    py::gil_scoped_release release;
    std::error_code error;
    if (!std::filesystem::is_directory(path, error) &&
        std::filesystem::is_regular_file(path, error)) {
      return ReadMeshFile(path);
    }
    ReadOptions options;
    options.threads = threads;
    return ReadAnimationFolder(path, options);
  }();
  return ReadResultTuple(std::move(read));
}

// Frames are copied out of the caller's array one at a time, as the writer asks for them.
FrameProducer CopyFramesOf(const AnimationView& view) {
  return [&view](uint32_t f, float* out) {
    std::copy_n(view.frame(f), size_t{view.num_vertices} * 3, out);
    return OkStatus();
  };
}

std::vector<uint32_t> TrianglesOf(const AnimationView& view) {
  return std::vector<uint32_t>(view.triangles, view.triangles + view.num_triangles * 3);
}

// Runs a writer with the GIL released (it only reads the caller's arrays); throws its error.
void WriteWithoutGil(const std::function<Status()>& write) {
  Status status;
  {
    py::gil_scoped_release release;
    status = write();
  }
  ThrowIfError(status);
}

void WriteAnimationArrays(const std::string& dir, const PositionsArray& positions,
                          const FacesArray& faces, const std::vector<std::string>& frame_names,
                          const py::object& attributes_dict, const std::string& format_name,
                          bool overwrite, unsigned threads) {
  const MeshFormat format = ValueOrThrow(ParseMeshFormat(format_name));
  const MeshAttributes attributes = AttributesOf(attributes_dict);
  const AnimationView view = ViewOfArrays(positions, faces, nullptr);
  const std::vector<uint32_t> triangles = TrianglesOf(view);
  WriteOptions options;
  options.overwrite = overwrite;
  options.threads = threads;
  const FrameProducer produce = CopyFramesOf(view);
  WriteWithoutGil([&] {
    return WriteAnimationFolder(view.num_vertices, view.num_frames, triangles, frame_names,
                                attributes, produce, dir, format, options);
  });
}

py::tuple ReadPointCacheFiles(const std::string& cache_path, const std::string& mesh_path,
                              unsigned threads) {
  ReadOptions options;
  options.threads = threads;
  Result<AnimationReadResult> read = [&] {
    py::gil_scoped_release release;
    return ReadPointCache(cache_path, mesh_path, options);
  }();
  return ReadResultTuple(std::move(read));
}

// Frame 0 of the caller's arrays with their attributes: the base mesh of a point cache.
AnimatedMesh FirstFrameOf(const AnimationView& view, MeshAttributes&& attributes) {
  AnimatedMesh mesh;
  mesh.num_vertices = view.num_vertices;
  mesh.num_frames = 1;
  mesh.positions.assign(view.frame(0), view.frame(0) + size_t{view.num_vertices} * 3);
  mesh.triangles = TrianglesOf(view);
  mesh.attributes = std::move(attributes);
  return mesh;
}

// The cache from the caller's positions, one frame copied at a time; format "" = from the
// path's extension. With mesh_path non-empty, first the base mesh (frame 0, faces, attributes)
// in mesh_format; it is removed again when the cache cannot be written.
void WritePointCacheArray(const std::string& path, const PositionsArray& positions,
                          const std::vector<double>& frame_times, const std::string& format_name,
                          bool overwrite, const std::string& mesh_path, const FacesArray& faces,
                          const py::object& attributes_dict, const std::string& mesh_format) {
  const PointCacheFormat format = ValueOrThrow(
      format_name.empty() ? PointCacheFormatForPath(path) : ParsePointCacheFormat(format_name));
  const AnimationView view = ViewOfArrays(positions, faces, nullptr);
  const FrameProducer produce = CopyFramesOf(view);
  if (mesh_path.empty()) {
    WriteWithoutGil([&] {
      return WritePointCache(view.num_vertices, view.num_frames, produce, path, format, overwrite,
                             frame_times);
    });
    return;
  }
  const MeshFormat base_format = ValueOrThrow(ParseMeshFormat(mesh_format));
  const AnimatedMesh base = FirstFrameOf(view, AttributesOf(attributes_dict));
  WriteWithoutGil([&] {
    Status status = WriteMeshFile(base, 0, mesh_path, base_format, overwrite);
    if (!status.ok()) return status;
    status = WritePointCache(view.num_vertices, view.num_frames, produce, path, format, overwrite,
                             frame_times);
    if (!status.ok()) {
      std::error_code ignored;
      std::filesystem::remove(mesh_path, ignored);
    }
    return status;
  });
}

// The glTF binary from the caller's arrays, one frame copied at a time.
void WriteGltfArrays(const std::string& path, const PositionsArray& positions,
                     const FacesArray& faces, const py::object& attributes_dict,
                     const std::vector<double>& frame_times, double fps, bool overwrite) {
  GltfWriteOptions options;
  options.fps = fps;
  options.frame_times = frame_times;
  options.overwrite = overwrite;
  const AnimationView view = ViewOfArrays(positions, faces, nullptr);
  const MeshAttributes attributes = AttributesOf(attributes_dict);
  WriteWithoutGil([&] {
    return WriteGltfAnimation(view.num_vertices, view.num_frames, TrianglesOf(view), attributes,
                              CopyFramesOf(view), path, options);
  });
}

// A scene file (glTF, or anything Assimp reads): both readers take an animation and an fps.
template <typename Options>
py::tuple ReadSceneFile(Result<AnimationReadResult> (*reader)(const std::string&, const Options&),
                        const std::string& path, const std::string& animation, double fps) {
  Options options;
  options.animation = animation;
  options.fps = fps;
  Result<AnimationReadResult> read = [&] {
    py::gil_scoped_release release;
    return reader(path, options);
  }();
  return ReadResultTuple(std::move(read));
}

py::tuple ReadGltfFile(const std::string& path, const std::string& animation, double fps) {
  return ReadSceneFile(&ReadGltfAnimation, path, animation, fps);
}

py::tuple ReadAssimpFile(const std::string& path, const std::string& animation, double fps) {
  return ReadSceneFile(&ReadAssimpAnimation, path, animation, fps);
}

py::tuple MakeProcedural(const std::string& kind_name, uint32_t frames, uint32_t resolution,
                         uint64_t seed) {
  const ProceduralKind kind = ValueOrThrow(ParseProceduralKind(kind_name));
  ProceduralOptions options;
  options.frames = frames;
  options.resolution = resolution;
  options.seed = seed;
  Result<AnimatedMesh> made = [&] {
    py::gil_scoped_release release;
    return MakeProceduralAnimation(kind, options);
  }();
  return AnimationTuple(ValueOrThrow(std::move(made)));
}

}  // namespace

void RegisterAnimation(py::module_& m) {
  m.def("read_animation", &ReadAnimationPath, py::arg("path"), py::arg("threads"),
        "read_animation(folder or mesh file, threads) -> (positions, faces, frame_names, "
        "report dict, frame_times, attributes dict)");
  m.def("write_animation", &WriteAnimationArrays, py::arg("dir"), py::arg("positions").noconvert(),
        py::arg("faces").noconvert(), py::arg("frame_names"), py::arg("attributes"),
        py::arg("format"), py::arg("overwrite"), py::arg("threads"),
        "ddc::WriteAnimationFolder from arrays, one frame copied at a time.");
  m.def("read_point_cache", &ReadPointCacheFiles, py::arg("cache"), py::arg("mesh"),
        py::arg("threads"),
        "read_point_cache(PC2/MDD file, base mesh file, threads) -> (positions, faces, "
        "frame_names, report dict, frame_times, attributes dict)");
  m.def("write_point_cache", &WritePointCacheArray, py::arg("path"),
        py::arg("positions").noconvert(), py::arg("frame_times"), py::arg("format"),
        py::arg("overwrite"), py::arg("mesh"), py::arg("faces").noconvert(), py::arg("attributes"),
        py::arg("mesh_format"),
        "ddc::WritePointCache from an array, one frame copied at a time; with mesh non-empty "
        "first ddc::WriteMeshFile of frame 0 with the faces and attributes.");
  m.def("write_gltf", &WriteGltfArrays, py::arg("path"), py::arg("positions").noconvert(),
        py::arg("faces").noconvert(), py::arg("attributes"), py::arg("frame_times"), py::arg("fps"),
        py::arg("overwrite"), "ddc::WriteGltfAnimation from arrays, one frame copied at a time.");
  m.def("read_gltf", &ReadGltfFile, py::arg("path"), py::arg("animation"), py::arg("fps"),
        "ddc::ReadGltfAnimation -> (positions, faces, frame_names, report dict with "
        "welded_vertex_of_input, frame_times, attributes dict)");
  m.def("is_gltf_path", &IsGltfPath, py::arg("path"), "ddc::IsGltfPath");
  m.def("read_assimp", &ReadAssimpFile, py::arg("path"), py::arg("animation"), py::arg("fps"),
        "ddc::ReadAssimpAnimation -> (positions, faces, frame_names, report dict with "
        "welded_vertex_of_input, frame_times, attributes dict)");
  m.def("is_assimp_path", &IsAssimpPath, py::arg("path"), "ddc::IsAssimpPath");
  m.attr("has_assimp") = HasAssimpSupport();
  m.def("procedural", &MakeProcedural, py::arg("kind"), py::arg("frames"), py::arg("resolution"),
        py::arg("seed"),
        "ddc::MakeProceduralAnimation -> (positions, faces, frame_names, frame_times)");
  py::list kinds;
  for (const ProceduralKind kind : {ProceduralKind::kTube, ProceduralKind::kCloth,
                                    ProceduralKind::kTwoComponent, ProceduralKind::kSphere}) {
    kinds.append(ProceduralKindName(kind));
  }
  m.attr("procedural_kinds") = kinds;
  py::list formats;
  for (const MeshFormat format :
       {MeshFormat::kObj, MeshFormat::kPlyBinaryLittleEndian, MeshFormat::kPlyAscii,
        MeshFormat::kPlyBinaryBigEndian, MeshFormat::kOff}) {
    formats.append(MeshFormatName(format));
  }
  m.attr("mesh_formats") = formats;
}

}  // namespace ddc::python
