# connectivity/: lossless, order-preserving triangle connectivity through Draco's Edgebreaker.
# connectivity: decoding (Draco's decoder only); connectivity_enc: encoding (Draco's encoder).
ddc_add_layer(NAME connectivity DEPENDS base bitstream SOURCES
  connectivity_decoder.cc
  draco_bridge_decoder.cc
  order_coding_shared.cc)
ddc_add_layer(NAME connectivity_enc DEPENDS connectivity bitstream_enc SOURCES
  connectivity_encoder.cc
  draco_bridge_encoder.cc)
