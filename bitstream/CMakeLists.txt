# bitstream/: byte I/O, the adaptive range coder and its models, the .ddm container.
# What reading a stream needs; the writers are their own layer, left out of the decoder.
ddc_add_layer(NAME bitstream DEPENDS base SOURCES
  adaptive_models.cc
  byte_io.cc
  container_reader.cc
  metadata_decoder.cc
  range_decoder.cc)
ddc_add_layer(NAME bitstream_enc DEPENDS bitstream SOURCES
  container_writer.cc
  metadata_encoder.cc
  range_encoder.cc)
