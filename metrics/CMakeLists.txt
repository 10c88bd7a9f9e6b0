# metrics/: KG, STED, RMSE and maximum error between two animations (ddcodec/metrics.h).
ddc_add_layer(NAME metrics DEPENDS base SOURCES
  compare_animations.cc
  diameter.cc
  edge_graph.cc
  sted.cc
  triangle_set.cc)
