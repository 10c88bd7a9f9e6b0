# laplacian/: discrete Laplacians, the Data Dependent fit, property checks, the sparse SPD solver.
# laplacian: building an operator and solving with it (what a decoder needs);
# laplacian_fit: fitting DD weights to data (the encoder and mesh processing).
ddc_add_layer(NAME laplacian DEPENDS base SOURCES
  mesh_topology.cc
  operators.cc
  properties.cc
  sparse_solver.cc)
ddc_add_layer(NAME laplacian_fit DEPENDS laplacian SOURCES
  dd_constraints.cc
  dd_fit.cc
  dd_projected_cg.cc)
