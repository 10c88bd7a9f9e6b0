# mesh/: animation files (OBJ, PLY, OFF folders), topology report, procedural animations.
ddc_add_layer(NAME mesh DEPENDS base SOURCES
  animation_reader.cc
  animation_writer.cc
  face_sink.cc
  file_buffer.cc
  mesh_format.cc
  obj_parser.cc
  off_parser.cc
  ply_parser.cc
  procedural.cc
  topology_report.cc)
