// SPDX-License-Identifier: Apache-2.0
// The public order mode (ddcodec/order_mode.h) as the connectivity layer spells it.
#ifndef DDC_CODEC_ORDER_MODE_SHARED_H_
#define DDC_CODEC_ORDER_MODE_SHARED_H_

#include "connectivity/connectivity_shared.h"
#include "ddcodec/order_mode.h"

namespace ddc::codec {

connectivity::OrderMode ToConnectivityOrderMode(OrderMode mode);
OrderMode FromConnectivityOrderMode(connectivity::OrderMode mode);

}  // namespace ddc::codec

#endif  // DDC_CODEC_ORDER_MODE_SHARED_H_
