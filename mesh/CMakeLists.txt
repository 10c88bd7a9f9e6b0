# mesh/: animation files (OBJ, PLY, OFF folders; PC2, MDD point caches; glTF 2.0 animations;
# FBX, Collada, ... through Assimp with DDC_WITH_ASSIMP), topology report, procedural animations.
if(DDC_WITH_ASSIMP)
  set(DDC_MESH_ASSIMP_SOURCES assimp_channels.cc assimp_evaluate.cc assimp_reader.cc
      assimp_scene.cc)
else()
  set(DDC_MESH_ASSIMP_SOURCES assimp_unavailable.cc)
endif()
ddc_add_layer(NAME mesh DEPENDS base SOURCES
  ${DDC_MESH_ASSIMP_SOURCES}
  assimp_extensions.cc
  animation_reader.cc
  animation_writer.cc
  face_sink.cc
  file_buffer.cc
  frame_format.cc
  glb_split.cc
  glb_writer.cc
  gltf_accessor.cc
  gltf_draco.cc
  gltf_evaluate.cc
  gltf_load.cc
  gltf_reader.cc
  gltf_sampler.cc
  gltf_scene.cc
  gltf_surface.cc
  gltf_tinygltf.cc
  mat4.cc
  mdd_format.cc
  mesh_format.cc
  obj_parser.cc
  off_parser.cc
  pc2_format.cc
  ply_parser.cc
  point_cache_io.cc
  polygon_attributes.cc
  procedural.cc
  sample_times.cc
  sampled_scene.cc
  temporary_file.cc
  topology_report.cc
  trajectory_weld.cc)
# tinygltf's own implementation: its warnings are not ours to fix.
set_source_files_properties(gltf_tinygltf.cc PROPERTIES COMPILE_OPTIONS "-w")
