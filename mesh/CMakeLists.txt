# mesh/: animation files (OBJ, PLY, OFF folders), topology report, procedural animations.
target_sources(ddcodec PRIVATE
  animation_reader.cc
  animation_writer.cc
  face_sink.cc
  file_buffer.cc
  frame_names.cc
  mesh_format.cc
  natural_sort.cc
  obj_parser.cc
  off_parser.cc
  ply_parser.cc
  procedural.cc
  topology_report.cc)
