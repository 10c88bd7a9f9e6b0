# pca/: trajectory PCA (CODDYAC), exact and streaming, and the coding of its basis.
target_sources(ddcodec PRIVATE
  basis_decoder.cc
  basis_encoder.cc
  basis_shared.cc
  streaming_pca.cc
  trajectory_layout.cc
  trajectory_pca.cc
  trajectory_rows.cc)
