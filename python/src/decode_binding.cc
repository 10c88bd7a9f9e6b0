// SPDX-License-Identifier: Apache-2.0
// decode, FrameDecoder, peek and inspect: the decoder-side API on Python bytes, with the GIL
// released while the library works. Safe on any bytes: the library's errors become exceptions.
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "arrays.h"
#include "attributes_dict.h"
#include "bindings.h"
#include "ddcodec/decoder.h"
#include "ddcodec/inspect.h"
#include "status_error.h"
#include "stream_bytes.h"

namespace py = pybind11;

namespace ddc::python {
namespace {

py::tuple DecodeBytes(const py::bytes& data, uint32_t first_frame, uint32_t frame_count,
                      const DecoderLimits& limits) {
  const StreamBytes stream(data);
  Result<AnimatedMesh> decoded = [&] {
    py::gil_scoped_release release;
    return DecodeFrames(stream.data, stream.size, first_frame, frame_count, limits);
  }();
  AnimatedMesh mesh = ValueOrThrow(std::move(decoded));
  py::array faces = FacesToArray(mesh.triangles);
  const uint32_t frames = mesh.num_frames;
  const uint32_t vertices = mesh.num_vertices;
  return py::make_tuple(PositionsToArray(std::move(mesh.positions), frames, vertices), faces,
                        mesh.frame_names, mesh.frame_times,
                        AttributesDict(std::move(mesh.attributes)));
}

FrameDecoder OpenFrameDecoder(const py::bytes& data, const DecoderLimits& limits) {
  const StreamBytes stream(data);
  Result<FrameDecoder> opened = [&] {
    py::gil_scoped_release release;
    return FrameDecoder::Open(stream.data, stream.size, limits);
  }();
  return ValueOrThrow(std::move(opened));
}

py::array_t<float> DecodeFrameRange(const FrameDecoder& decoder, uint32_t first, uint32_t count) {
  std::vector<float> positions(size_t{count} * decoder.num_vertices() * 3);
  const Status status = [&] {
    py::gil_scoped_release release;
    return decoder.DecodeFrames(first, count, positions.data());
  }();
  ThrowIfError(status);
  return PositionsToArray(std::move(positions), count, decoder.num_vertices());
}

py::dict StreamInfoDict(const StreamInfo& info) {
  py::dict d;
  d["format_version"] = info.format_version;
  d["vertices"] = info.num_vertices;
  d["triangles"] = info.num_triangles;
  d["frames"] = info.num_frames;
  d["basis_size"] = info.basis_size;
  d["laplacian"] = LaplacianKindName(info.laplacian);
  d["order"] = OrderModeName(info.order);
  d["vertex_order_kept"] = info.vertex_order_kept;
  return d;
}

py::dict PeekBytes(const py::bytes& data) {
  const StreamBytes stream(data);
  return StreamInfoDict(ValueOrThrow(PeekStreamInfo(stream.data, stream.size)));
}

// The object `ddinfo --json` prints, less its "file" key and the --verify fields.
py::dict InspectBytes(const py::bytes& data, const DecoderLimits& limits) {
  const StreamBytes stream(data);
  const StreamLayout layout = ValueOrThrow(InspectStream(stream.data, stream.size, limits));
  const auto metadata = ValueOrThrow(ReadStreamMetadata(stream.data, stream.size, limits));
  const auto names = ValueOrThrow(ReadStreamFrameNames(stream.data, stream.size, limits));
  const auto times = ValueOrThrow(ReadStreamFrameTimes(stream.data, stream.size, limits));
  const StreamInfo& info = layout.info;
  const double vertex_frames = double(info.num_vertices) * info.num_frames;
  auto bpfv = [&](uint64_t n) { return vertex_frames > 0 ? 8.0 * double(n) / vertex_frames : 0.0; };
  auto chunk = [&](const char* name, uint64_t offset, uint64_t bytes) {
    py::dict c;
    c["name"] = name;
    c["offset"] = offset;
    c["bytes"] = bytes;
    c["bpfv"] = bpfv(bytes);
    return c;
  };

  py::dict d;
  d["bytes"] = layout.total_bytes;
  d["bpfv"] = bpfv(layout.total_bytes);
  d.attr("update")(StreamInfoDict(info));
  py::dict options;
  for (const auto& [key, value] : metadata) options[py::str(key)] = py::str(value);
  py::list frame_names;
  for (const std::string& name : names) frame_names.append(py::str(name));
  d["metadata"] = options;
  d["frame_names"] = frame_names;
  py::list frame_times;
  for (const double t : times) frame_times.append(t);
  d["frame_times"] = frame_times;
  py::list chunks;
  chunks.append(chunk("header", 0, layout.header_bytes));
  for (const StreamChunk& c : layout.chunks) {
    py::dict entry = chunk(c.name.c_str(), c.offset, c.total_bytes);
    entry["id"] = c.id;
    entry["required"] = c.required;
    entry["payload_bytes"] = c.payload_bytes;
    chunks.append(entry);
  }
  if (layout.unknown_chunk_bytes > 0) {
    py::dict unknown = chunk("unknown", 0, layout.unknown_chunk_bytes);
    unknown.attr("pop")("offset");  // unknown chunks are scattered: ddinfo gives no offset
    chunks.append(unknown);
  }
  chunks.append(chunk("end", layout.total_bytes - layout.end_chunk_bytes, layout.end_chunk_bytes));
  d["chunks"] = chunks;
  return d;
}

void BindFrameDecoder(py::module_& m) {
  py::class_<FrameDecoder>(m, "FrameDecoder", "ddc::FrameDecoder (ddcodec/decoder.h).")
      .def(py::init(&OpenFrameDecoder), py::arg("data"), py::arg("limits"))
      .def_property_readonly("num_vertices", &FrameDecoder::num_vertices)
      .def_property_readonly("num_frames", &FrameDecoder::num_frames)
      .def_property_readonly("faces",
                             [](const FrameDecoder& d) { return FacesToArray(d.triangles()); })
      .def_property_readonly("frame_names", &FrameDecoder::frame_names)
      .def_property_readonly("frame_times", &FrameDecoder::frame_times)
      .def_property_readonly(
          "attributes",
          [](const FrameDecoder& d) { return AttributesDict(MeshAttributes(d.attributes())); },
          "The stream's attributes as a dict (a copy on each call).")
      .def("decode_frames", &DecodeFrameRange, py::arg("first"), py::arg("count"),
           "Frames [first, first + count) as a float32 (count, V, 3) array.");
}

}  // namespace

void RegisterDecode(py::module_& m) {
  m.def("decode", &DecodeBytes, py::arg("data"), py::arg("first_frame"), py::arg("frame_count"),
        py::arg("limits"),
        "decode(bytes, first_frame, frame_count (~0: all), DecoderLimits) -> "
        "(positions float32 (F, V, 3), faces int32 (T, 3), frame_names, frame_times, "
        "attributes dict)");
  m.def("peek", &PeekBytes, py::arg("data"), "The stream header as a dict.");
  m.def("inspect", &InspectBytes, py::arg("data"), py::arg("limits"),
        "What `ddinfo --json` prints of a stream, less 'file' and the --verify fields.");
  BindFrameDecoder(m);
}

}  // namespace ddc::python
