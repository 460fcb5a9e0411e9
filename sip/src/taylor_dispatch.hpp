// The one place where a runtime Taylor order and remainder mode become template arguments
// (private to sip). The orders are those the build instantiates (SIPLINE_SIP_ORDERS, generated
// sipline/sip/taylor_orders.hpp); an order outside them is the error of checkTaylorOrder.
//
//   withTaylorOrder(order, [&]<int N>() { ... });
//   withTaylorModel(order, mode, [&]<int N, RemainderMode M>() { ... });
#pragma once

#include <string>
#include <utility>

#include "sipline/sip/options.hpp"
#include "sipline/sip/taylor_orders.hpp"
#include "sipline/taylor/fwd.hpp"

namespace sipline::sip::detail {

template <class F, int... Ns>
void withTaylorOrderIn(int order, F&& f, std::integer_sequence<int, Ns...> /*orders*/) {
  const bool found = ((order == Ns ? (f.template operator()<Ns>(), true) : false) || ...);
  if (!found) checkTaylorOrder(order, "Taylor order");  // throws: not a built order
}

template <class F>
void withTaylorOrder(int order, F&& f) {
  withTaylorOrderIn(order, std::forward<F>(f), BuiltTaylorOrders{});
}

template <class F>
void withTaylorModel(int order, RemainderMode mode, F&& f) {
  withTaylorOrder(order, [&]<int N>() {
    switch (mode) {
      case RemainderMode::none:
        f.template operator()<N, RemainderMode::none>();
        return;
      case RemainderMode::truncation:
        f.template operator()<N, RemainderMode::truncation>();
        return;
      case RemainderMode::rigorous:
        f.template operator()<N, RemainderMode::rigorous>();
        return;
    }
  });
}

}  // namespace sipline::sip::detail
