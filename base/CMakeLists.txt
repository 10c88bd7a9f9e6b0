# base/: the ground types every layer uses (Status/Result, AnimatedMesh, the LaplacianKind
# names), the frame-name and frame-time rules that files and streams share, and their helpers. The lowest layer: depends on nothing.
ddc_add_layer(NAME base SOURCES
  animation.cc
  bounding_box.cc
  frame_names.cc
  frame_times.cc
  laplacian_kind.cc
  mesh_attributes.cc
  natural_sort.cc
  parallel.cc
  status.cc)
