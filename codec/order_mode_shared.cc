// SPDX-License-Identifier: Apache-2.0
#include "codec/order_mode_shared.h"

#include "ddcodec/order_mode.h"

namespace ddc {

const char* OrderModeName(OrderMode mode) {
  switch (mode) {
    case OrderMode::kAll:
      return "all";
    case OrderMode::kVertices:
      return "vertices";
    case OrderMode::kNone:
      return "none";
  }
  return "unknown";
}

Result<OrderMode> ParseOrderMode(const std::string& name) {
  for (const OrderMode mode : {OrderMode::kAll, OrderMode::kVertices, OrderMode::kNone}) {
    if (name == OrderModeName(mode)) return mode;
  }
  return Status(StatusCode::kInvalidArgument,
                "unknown order mode \"" + name + "\" (all, vertices, none)");
}

}  // namespace ddc

namespace ddc::codec {

connectivity::OrderMode ToConnectivityOrderMode(OrderMode mode) {
  switch (mode) {
    case OrderMode::kAll:
      return connectivity::OrderMode::kAll;
    case OrderMode::kVertices:
      return connectivity::OrderMode::kVertices;
    case OrderMode::kNone:
      return connectivity::OrderMode::kNone;
  }
  return connectivity::OrderMode::kAll;  // unreachable after ValidateEncoderOptions
}

OrderMode FromConnectivityOrderMode(connectivity::OrderMode mode) {
  switch (mode) {
    case connectivity::OrderMode::kAll:
      return OrderMode::kAll;
    case connectivity::OrderMode::kVertices:
      return OrderMode::kVertices;
    case connectivity::OrderMode::kNone:
      return OrderMode::kNone;
  }
  return OrderMode::kAll;  // unreachable: the decoder returns one of the three
}

}  // namespace ddc::codec
