# base/: the ground types every layer uses (Status/Result, AnimatedMesh) and their helpers.
target_sources(ddcodec PRIVATE
  animation.cc
  bounding_box.cc
  parallel.cc
  status.cc)
