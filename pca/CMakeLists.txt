# pca/: trajectory PCA (CODDYAC), exact and streaming, and the coding of its basis.
# pca: what decoding a basis needs; pca_enc: computing and coding one.
ddc_add_layer(NAME pca DEPENDS base bitstream SOURCES
  basis_decoder.cc
  basis_shared.cc)
ddc_add_layer(NAME pca_enc DEPENDS pca bitstream_enc SOURCES
  basis_encoder.cc
  streaming_pca.cc
  trajectory_layout.cc
  trajectory_pca.cc
  trajectory_rows.cc)
