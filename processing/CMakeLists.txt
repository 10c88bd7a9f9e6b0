# processing/: Laplacian mesh processing (curvature, smoothing, parameterization, editing,
# morphing, least-squares meshes) behind ddcodec/processing.h.
ddc_add_layer(NAME processing DEPENDS base laplacian laplacian_fit SOURCES
  curvature.cc
  editing.cc
  kinds.cc
  least_squares.cc
  linear_solve.cc
  morphing.cc
  operator.cc
  parameterization.cc
  shape.cc
  smoothing.cc)
