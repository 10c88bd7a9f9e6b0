# laplacian/: discrete Laplacians, the Data Dependent fit, property checks, the sparse SPD solver.
# laplacian: building an operator and solving with it (what a decoder needs);
# laplacian_fit: fitting DD weights to data (the encoder and mesh processing);
# laplacian_properties: the thesis's property checks (tests and benchmarks; Spectra), kept out
# of the decoder so that a decoder-only build needs no Spectra.
ddc_add_layer(NAME laplacian DEPENDS base SOURCES
  mesh_topology.cc
  operators.cc
  sparse_solver.cc)
ddc_add_layer(NAME laplacian_properties DEPENDS laplacian SOURCES
  properties.cc)
ddc_add_layer(NAME laplacian_fit DEPENDS laplacian SOURCES
  dd_constraints.cc
  dd_fit.cc
  dd_projected_cg.cc)
