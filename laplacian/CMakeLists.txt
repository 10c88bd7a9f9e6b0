# laplacian/: discrete Laplacians, the Data Dependent fit, property checks, the sparse SPD solver.
target_sources(ddcodec PRIVATE
  dd_constraints.cc
  dd_fit.cc
  dd_projected_cg.cc
  mesh_topology.cc
  operators.cc
  properties.cc
  sparse_solver.cc)
