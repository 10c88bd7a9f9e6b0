# codec/: the public API's implementation (headers in include/ddcodec/) and the encoder and
# decoder that join the modules. *_encoder.* files are encoder-only, *_decoder.* decoder-only,
# *_shared.* both: codec_dec holds the shared and decoder files, codec_enc the encoder's.
ddc_add_layer(NAME codec_dec DEPENDS base bitstream pca laplacian connectivity SOURCES
  # shared
  anchored_solver_shared.cc
  polygon_faces_shared.cc
  average_frame_shared.cc
  dd_weight_coding_shared.cc
  order_mode_shared.cc
  pipeline_shared.cc
  stream_metadata_shared.cc
  stream_parameters_shared.cc
  # decoder
  anchors_decoder.cc
  attributes_decoder.cc
  average_frame_decoder.cc
  chunk_table_decoder.cc
  dd_weight_decoder.cc
  decoder.cc
  integer_columns_decoder.cc
  stream_inspect_decoder.cc)
ddc_add_layer(NAME codec_enc
  DEPENDS codec_dec bitstream_enc pca_enc laplacian_fit connectivity_enc metrics SOURCES
  options.cc
  anchor_selection_encoder.cc
  point_grid_encoder.cc
  anchors_encoder.cc
  attributes_encoder.cc
  average_frame_encoder.cc
  dd_weight_encoder.cc
  delta_quantizer_encoder.cc
  encoder.cc
  integer_columns_encoder.cc
  pattern_search_encoder.cc
  presets_encoder.cc
  rate_control_encoder.cc
  rate_control_options_encoder.cc
  reference_extent_encoder.cc
  step_search_encoder.cc
  stream_metadata_encoder.cc)
