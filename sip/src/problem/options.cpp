// The options' one validation (see options.hpp).
#include "sipline/sip/options.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "sipline/sip/taylor_orders.hpp"
#include "util/bad_enumerator.hpp"
#include "util/number_text.hpp"

namespace sipline::sip {

namespace {

template <int... Ns>
std::vector<int> ordersOf(std::integer_sequence<int, Ns...> /*unused*/) {
  return {Ns...};
}

std::string joined(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

// Checks fields one after the other; the first that fails writes the message (its place from the
// sources, else the field's qualified name "Type::field") and every later check is skipped.
class FieldCheck {
 public:
  // `prefix`: the qualified name before the field's, "PlanOptions::" or "PlanOptions::alm.".
  FieldCheck(std::string prefix, const OptionSources& sources, std::string* error)
      : prefix_(std::move(prefix)), sources_(&sources), error_(error) {}

  // An integer field in `range`.
  FieldCheck& range(const char* field, int v, OptionRange r) {
    return require(field, v >= r.min && v <= r.max,
                   "expected an integer in [" + std::to_string(r.min) + ", " +
                       std::to_string(r.max) + "], got " + std::to_string(v));
  }
  // A number field in [lo, hi] (NaN is outside).
  FieldCheck& number(const char* field, double v, double lo, double hi) {
    return require(field, v >= lo && v <= hi,
                   "expected a number in [" + detail::numberText(lo) + ", " +
                       detail::numberText(hi) + "], got " + detail::numberText(v));
  }
  // A Taylor order this build instantiates.
  FieldCheck& taylorOrder(const char* field, int v) {
    range(field, v, ranges::kTaylorOrder);
    if (ok_) {
      try {
        checkTaylorOrder(v, "");
      } catch (const std::invalid_argument& e) {
        fail(field, std::string(e.what()).substr(2));  // after checkTaylorOrder's ": "
      }
    }
    return *this;
  }
  FieldCheck& require(const char* field, bool holds, const std::string& what) {
    if (ok_ && !holds) fail(field, what);
    return *this;
  }
  // The fields of a nested options object: "Type::member.field".
  FieldCheck nested(const char* member) const {
    FieldCheck c(prefix_ + member + ".", *sources_, error_);
    c.ok_ = ok_;
    return c;
  }
  bool ok() const { return ok_; }

 private:
  void fail(const char* field, const std::string& what) {
    ok_ = false;
    if (error_ != nullptr) *error_ = sources_->of(prefix_ + field) + ": " + what;
  }

  std::string prefix_;
  const OptionSources* sources_;
  std::string* error_;
  bool ok_ = true;
};

bool certifyValid(const CertifyOptions& o, FieldCheck c) {
  return c.taylorOrder("taylor_order", o.taylor_order)
      .range("max_depth", o.max_depth, ranges::kCertifyDepth)
      .range("threads", o.threads, ranges::kThreads)
      .ok();
}

bool almValid(const AlmOptions& o, FieldCheck c) {
  return c.range("max_outer_iterations", o.max_outer_iterations, {1, 10000})
      .range("max_inner_iterations", o.max_inner_iterations, {1, 100000})
      .number("constraint_tolerance", o.constraint_tolerance, 1e-14, 1.0)
      .number("optimality_tolerance", o.optimality_tolerance, 0.0, 1.0)
      .number("initial_penalty", o.initial_penalty, 1e-12, 1e12)
      .number("penalty_growth", o.penalty_growth, 1.0, 1e6)
      .number("max_penalty", o.max_penalty, 1.0, 1e20)
      .number("time_limit", o.time_limit, 1e-3, 1e7)
      .range("threads", o.threads, ranges::kThreads)
      .ok();
}

}  // namespace

bool EvaluateOptions::IsValid(std::string* error, const OptionSources& sources) const {
  return FieldCheck("EvaluateOptions::", sources, error)
      .taylorOrder("taylor_order", taylor_order)
      .range("grid_points", grid_points, ranges::kGridPoints)
      .range("interval_depth", interval_depth, ranges::kIntervalDepth)
      .range("bernstein_depth", bernstein_depth, ranges::kBernsteinDepth)
      .range("threads", threads, ranges::kThreads)
      .ok();
}

bool CertifyOptions::IsValid(std::string* error, const OptionSources& sources) const {
  return certifyValid(*this, FieldCheck("CertifyOptions::", sources, error));
}

bool PlanOptions::IsValid(std::string* error, const OptionSources& sources) const {
  FieldCheck c("PlanOptions::", sources, error);
  c.require("method", method != EvaluationMethod::interval,
            "plan supports taylor or grid, got interval")
      .taylorOrder("taylor_order", taylor_order)
      .range("grid_points", grid_points, ranges::kGridPoints)
      .require("safety", safety >= 0.0 && safety < 1.0,
               "expected a number in [0, 1), got " + detail::numberText(safety))
      .range("max_subdivisions", max_subdivisions, ranges::kSubdivisions);
  return c.ok() && almValid(alm, c.nested("alm")) &&
         certifyValid(certification, c.nested("certification"));
}

int checkRange(int value, OptionRange range, const std::string& where) {
  if (value < range.min || value > range.max) {
    throw std::invalid_argument(where + ": expected an integer in [" + std::to_string(range.min) +
                                ", " + std::to_string(range.max) + "], got " +
                                std::to_string(value));
  }
  return value;
}

const std::vector<int>& builtTaylorOrders() {
  static const std::vector<int> orders = ordersOf(BuiltTaylorOrders{});
  return orders;
}

int checkTaylorOrder(int order, const std::string& where) {
  checkRange(order, ranges::kTaylorOrder, where);
  for (int o : builtTaylorOrders()) {
    if (o == order) return order;
  }
  throw std::invalid_argument(where + ": Taylor order " + std::to_string(order) +
                              " is not built; this build has " + joined(builtTaylorOrders()) +
                              " (CMake option SIPLINE_SIP_ORDERS, any subset of 2..12)");
}

const char* toString(EvaluationMethod m) {
  switch (m) {
    case EvaluationMethod::taylor:
      return "taylor";
    case EvaluationMethod::grid:
      return "grid";
    case EvaluationMethod::interval:
      return "interval";
  }
  detail::badEnumerator("toString(EvaluationMethod)");
}

const char* toString(RemainderMode m) {
  switch (m) {
    case RemainderMode::none:
      return "none";
    case RemainderMode::truncation:
      return "truncation";
    case RemainderMode::rigorous:
      return "rigorous";
  }
  detail::badEnumerator("toString(RemainderMode)");
}

RemainderMode parseRemainderMode(const std::string& s, const std::string& where) {
  if (s == "none") return RemainderMode::none;
  if (s == "truncation") return RemainderMode::truncation;
  if (s == "rigorous") return RemainderMode::rigorous;
  throw std::invalid_argument(where + ": expected none, truncation or rigorous, got '" + s + "'");
}

EvaluationMethod parseEvaluationMethod(const std::string& s, const std::string& where) {
  if (s == "taylor") return EvaluationMethod::taylor;
  if (s == "grid") return EvaluationMethod::grid;
  if (s == "interval") return EvaluationMethod::interval;
  throw std::invalid_argument(where + ": expected taylor, grid or interval, got '" + s + "'");
}

const char* toString(JacobianMode m) {
  switch (m) {
    case JacobianMode::automatic:
      return "auto";
    case JacobianMode::analytic:
      return "analytic";
    case JacobianMode::jet:
      return "jet";
  }
  detail::badEnumerator("toString(JacobianMode)");
}

JacobianMode parseJacobianMode(const std::string& s, const std::string& where) {
  if (s == "auto") return JacobianMode::automatic;
  if (s == "analytic") return JacobianMode::analytic;
  if (s == "jet") return JacobianMode::jet;
  throw std::invalid_argument(where + ": expected auto, analytic or jet, got '" + s + "'");
}

}  // namespace sipline::sip
