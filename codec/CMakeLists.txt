# codec/: the public API's implementation (headers in include/ddcodec/) and the encoder/decoder that join the modules.
# *_encoder.* files are encoder-only, *_decoder.* decoder-only, *_shared.* both.
target_sources(ddcodec PRIVATE
  laplacian_kind.cc
  options.cc
  # shared
  anchored_solver_shared.cc
  average_frame_shared.cc
  dd_weight_coding_shared.cc
  pipeline_shared.cc
  stream_metadata_shared.cc
  stream_parameters_shared.cc
  # encoder
  anchor_selection_encoder.cc
  anchors_encoder.cc
  average_frame_encoder.cc
  dd_weight_encoder.cc
  delta_quantizer_encoder.cc
  encoder.cc
  integer_columns_encoder.cc
  rate_control_encoder.cc
  reference_extent_encoder.cc
  # decoder
  anchors_decoder.cc
  average_frame_decoder.cc
  chunk_table_decoder.cc
  dd_weight_decoder.cc
  decoder.cc
  integer_columns_decoder.cc
  stream_inspect_decoder.cc)
