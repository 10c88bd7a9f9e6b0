// SPDX-License-Identifier: Apache-2.0
// Internal helpers for propagating ddc::Status (Draco's DRACO_RETURN_IF_ERROR shape,
// zstd's RETURN_ERROR_IF). Not installed.
#ifndef DDC_BASE_STATUS_MACROS_H_
#define DDC_BASE_STATUS_MACROS_H_

#include <string>
#include <utility>

#include "ddcodec/status.h"

#define DDC_STATUS_CONCAT_INNER_(a, b) a##b
#define DDC_STATUS_CONCAT_(a, b) DDC_STATUS_CONCAT_INNER_(a, b)

// Evaluates expr (a Status); returns it from the enclosing function when not OK.
#define DDC_RETURN_IF_ERROR(expr)                      \
  do {                                                 \
    ::ddc::Status ddc_status_tmp_ = (expr);            \
    if (!ddc_status_tmp_.ok()) return ddc_status_tmp_; \
  } while (0)

// lhs = value of expr (a Result<T>), or return its Status from the enclosing function.
#define DDC_ASSIGN_OR_RETURN(lhs, expr) \
  DDC_ASSIGN_OR_RETURN_IMPL_(DDC_STATUS_CONCAT_(ddc_result_tmp_, __LINE__), lhs, expr)
#define DDC_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                               \
  if (!tmp.ok()) return tmp.status();              \
  lhs = std::move(tmp).value()

// Returns Status(code, msg) when cond holds. In debug builds the message also names the
// source line and the condition, to find the check that fired.
#ifdef NDEBUG
#define DDC_FAIL_IF(cond, code, msg)                                \
  do {                                                              \
    if (cond) return ::ddc::Status(::ddc::StatusCode::code, (msg)); \
  } while (0)
#else
#define DDC_FAIL_IF(cond, code, msg)                                                         \
  do {                                                                                       \
    if (cond)                                                                                \
      return ::ddc::Status(                                                                  \
          ::ddc::StatusCode::code,                                                           \
          std::string(msg) + " [" __FILE__ ":" + std::to_string(__LINE__) + ": " #cond "]"); \
  } while (0)
#endif

#endif  // DDC_BASE_STATUS_MACROS_H_
