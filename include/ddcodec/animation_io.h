// SPDX-License-Identifier: Apache-2.0
// Reading and writing animations as folders of mesh files, one file per frame (OBJ, PLY, OFF),
// or as point caches (PC2, MDD) beside a base mesh; reading glTF 2.0 and, through Assimp,
// FBX, Collada and other animated scenes; and a report of the mesh's topology (components,
// boundary, defects).
#ifndef DDCODEC_ANIMATION_IO_H_
#define DDCODEC_ANIMATION_IO_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/export.h"
#include "ddcodec/status.h"

namespace ddc {

// File formats. Wire-stable names (MeshFormatName): "obj", "ply" (binary little endian),
// "ply-ascii", "ply-be" (binary big endian), "off". Append only.
enum class MeshFormat : int {
  kObj = 0,                    // Wavefront OBJ: "v x y z" and "f a b c ..." lines, 1-based
  kPlyBinaryLittleEndian = 1,  // PLY "format binary_little_endian 1.0"
  kPlyAscii = 2,               // PLY "format ascii 1.0"
  kPlyBinaryBigEndian = 3,     // PLY "format binary_big_endian 1.0"
  kOff = 4,                    // Object File Format (ASCII "OFF")
};

// "obj", "ply", "ply-ascii", "ply-be", "off". Never null.
DDC_EXPORT const char* MeshFormatName(MeshFormat format);
// Inverse of MeshFormatName; also accepts "ply-le". kInvalidArgument for anything else.
DDC_EXPORT Result<MeshFormat> ParseMeshFormat(const std::string& name);
// The file extension written for a format, without the dot: "obj", "ply" or "off".
DDC_EXPORT const char* MeshFormatExtension(MeshFormat format);

// What the reader (or AnalyzeAnimation) found. Topology counts are computed from the
// triangles (after fan triangulation) and, for degenerate faces, frame 0's positions.
struct MeshReport {
  MeshFormat format = MeshFormat::kObj;  // of the files read (AnalyzeAnimation: kObj)
  uint32_t num_vertices = 0;
  uint32_t num_frames = 0;
  uint64_t num_triangles = 0;
  uint64_t num_input_faces = 0;     // polygons as stored in the files, before triangulation
  uint64_t num_polygons_split = 0;  // input faces with more than 3 corners (fan-triangulated)
  // Connected components of the graph whose nodes are the vertices used by at least one
  // triangle and whose edges are triangle edges (union-find). Unreferenced vertices are not
  // components: they are counted in num_unreferenced_vertices only.
  uint32_t num_components = 0;
  uint32_t num_unreferenced_vertices = 0;  // vertices used by no triangle
  // Triangles with a repeated vertex index, or with exactly zero area in frame 0 (computed
  // in double precision from the float32 positions).
  uint64_t num_degenerate_triangles = 0;
  // Undirected edges between distinct vertices, counted once each; an edge's incidence is
  // the number of triangles having it as a side.
  uint64_t num_edges = 0;
  uint64_t num_boundary_edges = 0;      // incidence 1
  uint64_t num_non_manifold_edges = 0;  // incidence > 2
  uint64_t bytes_read = 0;              // total size of the files read (0 for AnalyzeAnimation)
};

struct AnimationReadResult {
  AnimatedMesh animation;
  MeshReport report;
  // ReadGltfAnimation and ReadAssimpAnimation only (empty for every other reader):
  // welded_vertex_of_input[i] is the vertex of `animation` that input vertex i (primitives'
  // vertices concatenated in reading order; a glTF primitive with the same attribute and
  // target accessors as an earlier one of its mesh draws that one's vertices and adds none)
  // became, so a writer can give back every input vertex in its order. (Which primitive a triangle
  // came from: animation.attributes' face_groups.)
  std::vector<uint32_t> welded_vertex_of_input;
};

struct ReadOptions {
  // Worker threads parsing frames in parallel; 0 = std::thread::hardware_concurrency().
  // The result (and any error reported) does not depend on it.
  unsigned threads = 0;
};

// Reads a folder holding one mesh file per frame.
//   Files: the folder's entries whose extension (case-insensitive) is .obj, .ply or .off
//   (an entry that is not a readable regular file is an error); other files and names
//   starting with '.' are ignored. All mesh files must share one extension. Frames are the
//   files in natural order of their names without the extension ("2.obj" before "10.obj";
//   digit runs compare by value, see NaturalLess); frame_names = those names.
//   Per file: OBJ "v" lines (x y z, further values ignored) and "f" lines (1-based or negative
//   relative indices, "a/b/c" forms accepted; vn/vp/s/l/p and comments ignored); PLY ascii,
//   binary_little_endian or binary_big_endian with a "vertex" element (properties x, y, z of
//   any scalar type) and a "face" element (list "vertex_indices" or "vertex_index"), other
//   elements and properties skipped but those named below; OFF (also COFF/NOFF/STOFF-style
//   headers with extra per-vertex values ignored). Coordinates are converted to float32 with
//   correct rounding. Polygons with n > 3 corners are fan-triangulated (c0 ci ci+1), the same
//   way in every frame. Frame 0 defines the connectivity: every other frame must have the same
//   vertex count and the same face list (same polygons, same corner order).
//   Attributes (animation.attributes, ddcodec/mesh_attributes.h) come from frame 0's file
//   alone; later frames' attributes are neither read nor compared:
//     polygon_sizes: when a face has more than 3 corners (every format).
//     OBJ: "vt u [v]" (v 0 when missing, w ignored) and the faces' "a/ta[/na]" references
//       (1-based or negative, relative to the vt lines so far) give texcoords (the vt table as
//       read) and texcoord_indices; a face must give a texture coordinate at all of its corners
//       or at none (an error naming the line); when some faces have them and others none (an
//       object without a UV map, "f 1//1"), those others' corners get one shared (0, 0)
//       appended to the table; vt lines are dropped when no face uses them. "g name ..." gives the
//       groups (its words joined by one space; "g" alone and faces before the first g: "default");
//       without any "g", "o" lines give them the same way. "usemtl name" gives the materials (faces
//       before the first: name ""); the first "mtllib" the material library. Names in order of
//       first use, each once; a name holding a control byte is an error. Files without g/o (usemtl)
//       have no group (material) labels. OBJ "v x y z r g b" colours are not read.
//     PLY: vertex "u v", "s t" or "texture_u texture_v" (any scalar type) give a per-vertex
//       texture map; a face list "texcoord" (2 values per corner, MeshLab's) a per-corner one,
//       which wins over the per-vertex one; vertex "red green blue [alpha]" of type uchar
//       (k / 255) or float / double (as they are, in [0, 1]: else an error naming the vertex)
//       give the colours (of other types they are skipped).
//     OFF: polygons only (COFF colours are not read).
// Errors (each message names the file, and the line for text parse errors):
//   kIoError: missing folder, not a folder, unreadable file.
//   kInvalidArgument: empty folder or no mesh files, mixed extensions, parse error, index out
//     of range, NaN/Inf or out-of-float32-range coordinate, a face with fewer than 3 corners,
//     a file with no vertices or no faces, a vertex count that differs from frame 0 (names the
//     frame and both counts), a face list that differs from frame 0 (names the frame and the
//     first differing face), unsupported PLY/OFF variants.
//   kResourceExhausted: allocation failed.
//   With several bad frames the error reported is that of the lowest-numbered one.
// Degenerate faces, unreferenced vertices and non-manifold edges are accepted and counted in
// the report. Safe on untrusted files (sizes are checked against the data before allocating).
// Thread-safe: calls share no state.
DDC_EXPORT Result<AnimationReadResult> ReadAnimationFolder(const std::string& dir,
                                                           const ReadOptions& options = {});

// Reads one mesh file (format from its extension) as a one-frame animation; frame_names holds
// the file name without extension. Same rules and errors as ReadAnimationFolder.
DDC_EXPORT Result<AnimationReadResult> ReadMeshFile(const std::string& path);

// The topology report of an animation already in memory (bytes_read = 0, format = kObj).
// Errors: kInvalidArgument when ValidateAnimation fails. Thread-safe.
DDC_EXPORT Result<MeshReport> AnalyzeAnimation(const AnimatedMesh& animation);

struct WriteOptions {
  // Replace an existing non-empty output folder (its old content is removed only after the
  // new one is complete). Without it such a folder is refused.
  bool overwrite = false;
  // Worker threads formatting frames; 0 = std::thread::hardware_concurrency().
  unsigned threads = 0;
};

// Writes one file per frame into dir: "<name>.<ext>" with name = frame_names[f], or, when
// frame_names is empty, f zero-padded to max(4, digits(num_frames - 1)) ("0000.obj", ...).
// Coordinates are written as the shortest decimal that reads back to the same float32
// (std::to_chars), so ReadAnimationFolder returns bit-identical positions, the same triangles
// and the same frame names. Binary PLY stores float32 x, y, z and "list uchar int" (uint
// counts when a face has more than 255 corners).
// Attributes, in every frame's file, as far as the format holds them:
//   faces: the polygons (attributes.polygon_sizes), else the triangles; a polygon whose fan
//     triangles disagree on a written attribute (texture coordinate fan; OBJ: group, material)
//     is written as its triangles.
//   OBJ: "mtllib" first, the vt table after the vertices, "g" / "usemtl" lines where the label
//     changes (an empty group name as "g", which reads back as "default"), faces "a/ta".
//   PLY: texture coordinates as vertex "float u, v" when every corner at a vertex has the
//     same one, else as a face "list uchar float texcoord"; colours as "uchar red green blue
//     [alpha]" (round(c * 255)) when every value is exactly k / 255, else as float.
//   OFF: polygons only. Neither PLY nor OFF stores labels; OBJ and OFF store no colours.
// So a folder ReadAnimationFolder read writes back (in its format) to one that reads back with
// equal attributes, as long as OBJ names are single-spaced words without '#'.
// All or nothing: files are written into a temporary sibling folder that is renamed to dir at
// the end; on error nothing is left behind (missing parent folders are created, and removed
// again on failure). An existing empty dir is replaced; an existing non-empty one only with
// options.overwrite.
// Errors: kInvalidArgument: ValidateAnimation fails; a frame name is empty, ".", "..", holds
//   '/', '\\' or NUL, or the names do not sort naturally in frame order (the files would read
//   back in another order) or are not unique. kIoError: dir exists and is not an empty folder
//   (without overwrite) or is a file; a file or folder cannot be created, written or renamed.
// Thread-safe for distinct dirs.
DDC_EXPORT Status WriteAnimationFolder(const AnimatedMesh& animation, const std::string& dir,
                                       MeshFormat format, const WriteOptions& options = {});

// Fills `positions` (num_vertices x 3 floats) with frame `frame`. Called from several writer
// threads at once, once per frame, in no particular order: it must be thread-safe. A non-OK
// status aborts the write (nothing is left behind) and is returned.
using FrameProducer = std::function<Status(uint32_t frame, float* positions)>;

// WriteAnimationFolder for frames produced on demand (e.g. by ddc::FrameDecoder), so that the
// whole animation is never held: one frame per writer thread at a time. The counts, triangles,
// names and attributes must satisfy ValidateAnimation's rules ({} for no attributes); every
// produced coordinate must be finite. Same files, names, guarantees and errors as the overload
// above.
DDC_EXPORT Status WriteAnimationFolder(uint32_t num_vertices, uint32_t num_frames,
                                       const std::vector<uint32_t>& triangles,
                                       const std::vector<std::string>& frame_names,
                                       const MeshAttributes& attributes,
                                       const FrameProducer& produce, const std::string& dir,
                                       MeshFormat format, const WriteOptions& options = {});

// Writes frame `frame` of an animation as one mesh file at `path` (any extension; the
// content follows `format`), formatted as WriteAnimationFolder formats a frame (with the
// animation's attributes, so the base mesh of a point cache keeps them). With
// vertex_scalars (num_vertices values) and a PLY format, each vertex also gets a
// "property float <scalar_name>" after x, y, z (which ReadMeshFile skips). Written to a
// temporary sibling and renamed, so `path` is either replaced whole or left as it was;
// an existing file is replaced only with overwrite.
// Errors: kInvalidArgument: ValidateAnimation fails, frame >= num_frames, vertex_scalars
//   non-empty with a wrong size, a non-finite scalar, or with OBJ/OFF; scalar_name empty
//   or not made of letters, digits and '_'. kIoError: path exists and !overwrite, or it
//   cannot be written. Thread-safe for distinct paths.
DDC_EXPORT Status WriteMeshFile(const AnimatedMesh& animation, uint32_t frame,
                                const std::string& path, MeshFormat format, bool overwrite = false,
                                const std::vector<float>& vertex_scalars = {},
                                const std::string& scalar_name = "quality");

// Point caches: one file holding every frame's positions and no connectivity, which comes
// from a separate base mesh. Wire-stable names (PointCacheFormatName): "pc2", "mdd". Append only.
enum class PointCacheFormat : int {
  kPc2 = 0,  // Blender / 3ds Max "POINTCACHE2": little endian, start frame and sample rate
  kMdd = 1,  // LightWave / Blender MDD: big endian, one time (seconds) per frame
};

// "pc2" or "mdd". Never null.
DDC_EXPORT const char* PointCacheFormatName(PointCacheFormat format);
// Inverse of PointCacheFormatName. kInvalidArgument for anything else.
DDC_EXPORT Result<PointCacheFormat> ParsePointCacheFormat(const std::string& name);
// The format a path's extension names: .pc2 or .mdd, case-insensitive. kInvalidArgument
// (naming the path) for any other extension.
DDC_EXPORT Result<PointCacheFormat> PointCacheFormatForPath(const std::string& path);

// Reads an animation from a point cache (format from cache_path's extension, see
// PointCacheFormatForPath) and the base mesh file mesh_path (anything ReadMeshFile reads),
// which gives the connectivity and the attributes; its own positions are not used. frame_names
// is empty (caches store none). PC2: signature "POINTCACHE2\0", version 1, then the point and
// sample counts; MDD: frame and point counts, then one time per frame (a file one frame longer
// than that, as Blender's exporter writes, has a rest frame first, which is skipped). The
// stored start frame, sample rate and times are only checked to be finite. frame_times: MDD's times
// when they increase (else empty: some exporters write zeros); empty for PC2, whose start and rate
// count frames at a rate it does not store. report is the base mesh's, with num_frames and
// bytes_read (both files) of the whole animation. The cache is read whole into memory once before
// its positions are copied out (peak about twice the positions' size).
// Errors (each names the file concerned):
//   kIoError: a file is missing or unreadable.
//   kInvalidArgument: cache_path's extension is not .pc2 / .mdd; ReadMeshFile's errors for
//     mesh_path; in the cache: a bad signature or version, a zero or negative count, counts
//     whose size overflows, a file shorter or longer than its header says (both sizes named),
//     a NaN or infinite time or coordinate (frame and point named); a point count that differs
//     from the mesh's vertex count (names both files and both counts).
//   kResourceExhausted: allocation failed.
// Safe on untrusted files: sizes are checked against the file length before allocating.
// options is accepted for symmetry with ReadAnimationFolder; the result does not depend on
// it. Thread-safe: calls share no state.
DDC_EXPORT Result<AnimationReadResult> ReadPointCache(const std::string& cache_path,
                                                      const std::string& mesh_path,
                                                      const ReadOptions& options = {});

// Writes the animation's positions as a point cache at `path` (any extension; the content
// follows `format`); the connectivity is not stored (write it with WriteMeshFile). Positions
// are stored as float32 bit-exactly, so ReadPointCache returns them unchanged. PC2 stores
// start frame 0 and sample rate 1 (one sample per frame); MDD stores frame f's time as the
// animation's frame_times[f] rounded to float32, or f / 30 seconds without frame times. All or
// nothing: written into a hidden temporary sibling, flushed and renamed into place, so `path` is
// either the complete new file or as it was; on error nothing is left behind. Without overwrite an
// existing path is refused and never replaced (also one created meanwhile). Errors:
// kInvalidArgument: ValidateAnimation fails, or a count above 2^31 - 1 (the formats'
//   int32). kIoError: path exists and !overwrite, is a folder, or cannot be written (names the
//   path and the system error). Thread-safe for distinct paths.
DDC_EXPORT Status WritePointCache(const AnimatedMesh& animation, const std::string& path,
                                  PointCacheFormat format, bool overwrite = false);

// WritePointCache for frames produced on demand (e.g. by ddc::FrameDecoder), so that the
// whole animation is never held: produce is called once per frame, in frame order, on the
// calling thread. Every produced coordinate must be finite (kInvalidArgument naming the frame
// otherwise); a non-OK status from produce aborts the write (nothing left behind) and is
// returned. Counts must be nonzero. frame_times: empty, or the frames' times (MDD stores them;
// kInvalidArgument unless one per frame, finite and increasing). Same format, guarantees and
// errors as the overload above.
DDC_EXPORT Status WritePointCache(uint32_t num_vertices, uint32_t num_frames,
                                  const FrameProducer& produce, const std::string& path,
                                  PointCacheFormat format, bool overwrite = false,
                                  const std::vector<double>& frame_times = {});

// Options of WriteGltfAnimation.
struct GltfWriteOptions {
  // When frames are shown (the animation's key times). fps > 0: frame f at f / fps seconds.
  // fps = 0: at frame_times (the AnimatedMesh overload: the animation's frame_times when this
  // is empty), moved to start at 0 when the first is negative (glTF times are >= 0); at 30
  // fps when there are no times either. Finite and >= 0.
  double fps = 0.0;
  std::vector<double> frame_times;  // empty, or one per frame, finite and increasing
  bool overwrite = false;           // replace an existing file at the path
};

// The most frames WriteGltfAnimation writes: the weights animation holds F x (F - 1) floats
// (16 MiB at this limit). Longer animations: a point cache, or a frame range.
inline constexpr uint32_t kMaxGltfFrames = 2048;

// Writes the animation as one binary glTF 2.0 file (.glb, any extension accepted) that
// standard viewers play: one node, one mesh, TRIANGLES primitives (indices UNSIGNED_SHORT
// when the glTF vertices are fewer than 65536, else UNSIGNED_INT) whose POSITION is frame 0,
// and, for F > 1, F - 1 morph targets (target f - 1 = frame f - frame 0, as float32) driven by
// one animation: a LINEAR "weights" sampler with the frame times as key times (see
// GltfWriteOptions) and one-hot weights (at key f only target f - 1 is 1; at key 0 all are 0),
// so that playback interpolates consecutive frames linearly. mesh.weights are zeros. No
// normals (viewers compute them).
// Attributes (glTF is per vertex; the animation's static attributes, AnimatedMesh::attributes):
//   glTF vertices: one per distinct (vertex, texture coordinate index) pair the corners use
//     (texture seams split a vertex; a vertex no corner uses keeps one copy), in vertex
//     order, so ReadGltfAnimation's welding gives the animation's vertices back in order;
//     every frame's positions and displacements are expanded to them.
//   TEXCOORD_0: float VEC2, v flipped to glTF's top-left origin (v = 1 - v in float32).
//   COLOR_0: float VEC3 or VEC4 (color_channels).
//   Primitives: one per (group, material) pair, in order of first appearance over the
//     triangles (so triangles read back grouped by primitive); all share the vertex
//     accessors (POSITION, TEXCOORD_0, COLOR_0, targets), each has its own indices. With group
//     labels each primitive's extras hold {"ddcodec_group": "<group name>"}, which
//     ReadGltfAnimation reads back as the group. Materials: one per non-empty material name
//     ("name" and a default pbrMetallicRoughness); the name "" (no material) gives primitives
//     without one. Names are written as UTF-8; bytes that are not UTF-8 are read as Latin-1.
//   Not stored: polygons (glTF holds triangles only: they come back fan-triangulated, as the
//     animation's triangles are) and material_library.
// Precision: a viewer's position at key f, frame 0 + 1 * target, is computed in float32
// and equals frame f bit for bit where a coordinate of frame f and of frame 0 are within a factor
// 2 of each other (same sign: Sterbenz), and is otherwise within one ulp of the larger of the
// two magnitudes (the displacement is frame f - frame 0 rounded to float32).
// A single frame gives a static mesh without animation.
// All or nothing: written into a hidden temporary sibling, flushed and renamed into place;
// without overwrite an existing path is never replaced (also one created meanwhile).
// Memory: frames are written as produced, holding frame 0 and the current one; the JSON part,
// the vertex split, the indices, texture coordinates, colours and the weights are built in
// memory.
// Errors:
//   kInvalidArgument: ValidateAnimation fails (attributes included); more than kMaxGltfFrames
//     frames (the limit named); fps negative or not finite, frame times not one per frame, finite
//     and increasing, or key times that repeat in float32 (fps too large, times too close); a file
//     above the format's 4 GiB; a non-finite produced coordinate, or a displacement from frame 0
//     that overflows float32 (frame and vertex named).
//   kIoError: the path exists and !options.overwrite, is a folder, its folder is missing, or
//     it cannot be written (naming the path and the system error).
// Thread-safe for distinct paths.
DDC_EXPORT Status WriteGltfAnimation(const AnimatedMesh& animation, const std::string& path,
                                     const GltfWriteOptions& options = {});

// WriteGltfAnimation for frames produced on demand (e.g. by ddc::FrameDecoder): produce is
// called once per frame, in frame order, on the calling thread; a non-OK status from it
// aborts the write (nothing left behind) and is returned. triangles: 3 indices per triangle,
// each below num_vertices; counts nonzero; attributes: valid for them (ddcodec/
// mesh_attributes.h; kInvalidArgument "attributes: ..." otherwise), {} when there are none.
// Same content, guarantees and errors as above.
DDC_EXPORT Status WriteGltfAnimation(uint32_t num_vertices, uint32_t num_frames,
                                     const std::vector<uint32_t>& triangles,
                                     const MeshAttributes& attributes, const FrameProducer& produce,
                                     const std::string& path, const GltfWriteOptions& options = {});

struct GltfReadOptions {
  // The animation to sample: its name, or its decimal index when no animation has that name;
  // empty = the first.
  std::string animation;
  // > 0: sample at start + k / fps (k = 0, 1, ...) up to the animation's end. 0: at the union
  // of the animation's keyframe times (sorted, deduplicated), or at 30 fps when that union
  // holds more than 10 000 times.
  double fps = 0;
};

// Reads a glTF 2.0 animation (.glb, or .gltf with external or data-URI buffers) and samples
// it into an AnimatedMesh, evaluated per the glTF 2.0 specification:
//   Geometry: the meshes of the default scene's nodes (scene 0 without one; every root node
//   without scenes), depth first in node order, each mesh's primitives in order; only mode 4
//   (triangles, indexed or not) is accepted. KHR_draco_mesh_compression primitives are decoded
//   with Draco (their morph targets stay plain accessors, in the decoded vertex order).
//   Sparse and normalized integer accessors are read as the spec defines them.
//   Morph targets: position displacements weighted by the node's (else the mesh's) default
//   weights, overridden by the animation's "weights" channels. Skins: linear blend skinning
//   with joint matrices = global(joint) * inverseBindMatrix over JOINTS_0/WEIGHTS_0 (and
//   _1); a skinned mesh ignores its node's transform, other meshes get their node's global
//   transform. Node TRS channels animate the hierarchy. Samplers: LINEAR (slerp for
//   rotations), STEP, CUBICSPLINE; times outside the keys clamp to the first / last key.
//   Welding: input vertices whose positions are bit-identical (float32) in every frame become
//   one vertex, so triangle soups get connectivity; welded vertices are numbered in order of
//   first appearance. welded_vertex_of_input is filled (see above).
//   Attributes (animation.attributes; static: read once, they do not depend on the time):
//     texcoords: TEXCOORD_0 (float, or normalized unsigned byte / short), flipped to OBJ's
//       bottom-left origin (v = 1 - v, in float32: exact for v in [0.5, 1] and for dyadic values
//       such as k / 256), per triangle corner: a corner gets its input vertex's (u, v), so
//       welded vertices of different UVs (seams) keep them apart; the table holds each distinct
//       (u, v) once, in order of first use by a corner. Primitives without TEXCOORD_0 get (0, 0)
//       when others have it.
//     colors: COLOR_0 (VEC3 / VEC4, float or normalized unsigned byte / short), clamped into
//       [0, 1]; color_channels is 4 when a primitive has RGBA, else 3; primitives without
//       COLOR_0 are white (alpha 1). A welded vertex takes the colour of the first input
//       vertex welded into it (input vertices of one position that disagree: the first wins).
//     face_groups: per primitive: the primitive's extras "ddcodec_group" string (as
//       WriteGltfAnimation writes it), else the mesh's name ("mesh<i>" when unnamed, i its
//       index in the file), followed by "/<p>" (the primitive's index in its mesh) when the mesh
//       has several primitives. A group is a name: primitives of equal names (a mesh drawn
//       by two nodes, or one group written as several primitives) share it; group_names in
//       order of first appearance.
//     face_materials (when a drawn primitive has a material): its "name", "material<i>" when
//       unnamed; faces of primitives without a material get the name "" (no material);
//       material_names in order of first appearance. material_library stays empty.
//     Control bytes in names become '_'. Draco primitives: TEXCOORD_0 and COLOR_0 as the
//     extension names them. No polygons (glTF stores triangles only).
//   frame_names is empty; frame_times are the sample times (seconds, as in the file); report is
//   AnalyzeAnimation's of the welded mesh, with bytes_read.
// Errors (each message names the file, and the element: "animation 'walk'", "mesh 0
// primitive 1", "accessor 3", ...):
//   kIoError: the file or an external buffer is missing or unreadable.
//   kInvalidArgument: not valid glTF / truncated .glb; no animation, or none by that name or
//     index; no triangle primitive; a non-triangle primitive mode; a primitive without
//     POSITION; accessors out of their buffers or of an unsupported type; morph target counts
//     that differ between primitives of one mesh; a weights channel whose size does not fit;
//     an undecodable Draco primitive; fps negative or not finite; NaN/Inf results.
//   kResourceExhausted: allocation failed.
// Thread-safe: calls share no state.
DDC_EXPORT Result<AnimationReadResult> ReadGltfAnimation(const std::string& path,
                                                         const GltfReadOptions& options = {});

// True when path ends in .glb or .gltf (case-insensitive).
DDC_EXPORT bool IsGltfPath(const std::string& path);

struct AssimpReadOptions {
  // The aiAnimation to sample: its name, or its decimal index when no animation has that
  // name; empty = the first.
  std::string animation;
  // As GltfReadOptions::fps: > 0: start + k / fps up to the animation's last key; 0: the
  // union of its key times, or 30 fps when that union holds more than 10 000 times.
  double fps = 0;
};

// Reads an animated scene with Assimp (FBX, Collada .dae, DirectX .x, MilkShape .ms3d, SMD,
// 3DS, Blitz3D, ...: the formats IsAssimpPath names, or any file Assimp imports) and samples
// it into an AnimatedMesh. Only with HasAssimpSupport(); otherwise kInvalidArgument saying the
// library was built without Assimp. Evaluated as follows:
//   Import: aiProcess_Triangulate and aiProcess_ValidateDataStructure only (nothing that
//   reorders or joins vertices: welding is done here). Faces that are not triangles after
//   Triangulate (points, lines) are dropped; a mesh left without triangles is not drawn.
//   Geometry: the meshes the node hierarchy draws, depth first from the root in child order,
//   each node's meshes in its order (a mesh drawn by two nodes is two instances).
//   Time: key times are in ticks, seconds = ticks / mTicksPerSecond; mTicksPerSecond 0 ("not
//   specified") is read as 25, as Assimp's viewer plays it. frame_times holds the sample
//   times in seconds.
//   Nodes: a node with a channel (aiNodeAnim, matched by node name; the first node of that
//   name, in the order above) gets T * R * S from its position, rotation and scaling keys,
//   interpolated linearly (rotations: slerp along the shorter arc); a kind of key the channel
//   lacks keeps the node's own transform's component (aiMatrix4x4::Decompose). Before the
//   first key and after the last, the first / last key holds: mPreState / mPostState are
//   read as aiAnimBehaviour_CONSTANT (DEFAULT, LINEAR and REPEAT are not honoured). Nodes
//   without a channel keep their transform; a channel naming no node is ignored.
//   Morph: a mesh's aiAnimMesh targets (absolute positions) blend as base + sum of
//   w_i * (target_i - base), whatever aiMesh::mMethod says, with the weights of the
//   aiMeshMorphAnim channel named after the drawing node (else after the mesh), linearly
//   interpolated between keys (a target a key omits weighs 0 there); without a channel,
//   the targets' aiAnimMesh::mWeight.
//   Skins: linear blend skinning after morphing, v' = sum of w_i * global(bone node_i) *
//   mOffsetMatrix_i * v over the mesh's aiBones (bones matched to nodes by name). The mesh
//   node's own transform is not applied on top: the offset matrices take the mesh's vertices
//   into the bone's space, so the result is in scene space. (Assimp's FBX importer folds the
//   mesh node's bind transform into them: inverse(TransformLink) * Transform. Its Collada and
//   glTF importers give the inverse bind matrices; glTF's rule ignores the node too.) Weights
//   are used as stored (not normalized); a vertex no bone weighs follows its node's global
//   transform. Meshes without bones get their node's global transform.
//   Not supported: vertex-keyframe channels (aiMeshAnim: an error), cameras, lights.
//   Welding and welded_vertex_of_input as ReadGltfAnimation; frame_names is empty; report is
//   AnalyzeAnimation's of the welded mesh, with bytes_read.
//   Attributes as ReadGltfAnimation's, from each drawn aiMesh: texture coordinate channel 0
//   (u, v: Assimp's origin is already the bottom left), colour channel 0 (always RGBA:
//   color_channels 4), the group is the aiMesh's name ("mesh<i>" when unnamed, i its index in
//   aiScene::mMeshes; meshes of one name share a group), the material its AI_MATKEY_NAME
//   ("material<i>" when unnamed). No polygons: Triangulate splits them on import.
// Errors (each message names the file, and the element: "animation 'walk' channel 3 'Hips'",
// "mesh 2 'Body' bone 4 'Arm'", ...):
//   kIoError: the file is missing or not a regular file.
//   kInvalidArgument: Assimp cannot import it (its GetErrorString() quoted); "FILE: no
//     animation"; none by that name or index; no mesh with triangles drawn; no key in the
//     animation; a bone naming no node; indices or weights out of range; non-decreasing key
//     times broken; aiMeshAnim channels; fps negative or not finite; NaN/Inf input or result;
//     built without Assimp.
//   kResourceExhausted: allocation failed.
// Thread-safe: one Assimp::Importer per call, Assimp's logger never created.
DDC_EXPORT Result<AnimationReadResult> ReadAssimpAnimation(const std::string& path,
                                                           const AssimpReadOptions& options = {});

// True when the path's extension (case-insensitive) is one ddcodec routes to Assimp: .fbx,
// .dae, .zae, .x, .ms3d, .smd, .vta, .md2, .md3, .md5mesh, .mdc, .mdl, .3ds, .ase, .ask, .b3d,
// .bvh, .csm, .iqm, .irr, .lws, .lwo, .ogex, .pmx, .blend, .assbin (formats Assimp 5.2 imports
// that can be animated; many of them, e.g. .md2, .md3, .blend, import without animation).
// Never .obj, .ply, .off, .glb or .gltf, which have readers of their own. The same in a
// build without Assimp (ReadAssimpAnimation then explains).
DDC_EXPORT bool IsAssimpPath(const std::string& path);

// True when the library was built with Assimp (CMake option DDC_WITH_ASSIMP).
DDC_EXPORT bool HasAssimpSupport();

// Natural order of file names, as ReadAnimationFolder sorts them: digit runs compare by
// numeric value ("2" < "10"), other characters bytewise; names equal in that sense
// ("01" and "1") are ordered bytewise, so the order is total. Returns true when a < b.
DDC_EXPORT bool NaturalLess(const std::string& a, const std::string& b);

}  // namespace ddc

#endif  // DDCODEC_ANIMATION_IO_H_
