# mesh/: animation files (OBJ, PLY, OFF folders; PC2, MDD point caches), topology report,
# procedural animations.
ddc_add_layer(NAME mesh DEPENDS base SOURCES
  animation_reader.cc
  animation_writer.cc
  face_sink.cc
  file_buffer.cc
  glb_writer.cc
  mdd_format.cc
  mesh_format.cc
  obj_parser.cc
  off_parser.cc
  pc2_format.cc
  ply_parser.cc
  point_cache_io.cc
  procedural.cc
  temporary_file.cc
  topology_report.cc)
