// The problem's uncertain parameters (spec `uncertain`, docs/method.md section 9): payloads and
// mass scales change the model's inertias, friction ranges the friction rows.
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sipline/sip/problem.hpp"

namespace sipline::sip {

namespace {

// At most this many parameters with a range: the certificate takes 2^p corners.
constexpr int kMaxRangedParameters = 6;

std::string shortNumber(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

namespace {

[[noreturn]] void failAt(const SourceLocation& where, const std::string& what) {
  throw std::invalid_argument(where.describe() + ": " + what);
}

// The body a mass scale names: a body's first link (a link welded into another body, or an
// unknown one, is an error naming the entry).
int massScaleBody(const Model& model, const MassScaleSpec& s, const std::string& urdf) {
  for (int b = 0; b < model.numBodies(); ++b) {
    if (model.body(b).name == s.link) return b;
  }
  for (int b = 0; b < model.numBodies(); ++b) {
    for (const auto& l : model.body(b).links) {
      if (l == s.link) {
        failAt(s.where, "link '" + s.link + "' is welded by fixed joints into body '" +
                            model.body(b).name +
                            "': a mass scale scales a whole body, name that link");
      }
    }
  }
  failAt(s.where, "unknown link '" + s.link + "' in " + urdf);
}

UncertainParameter massScaleParameter(const MassScaleSpec& s) {
  UncertainParameter p;
  p.name = "mass_scale[" + s.link + "]";
  p.lo = s.lo;
  p.hi = s.hi;
  p.nominal =
      std::isnan(s.nominal) ? (s.lo <= 1.0 && 1.0 <= s.hi ? 1.0 : 0.5 * (s.lo + s.hi)) : s.nominal;
  return p;
}

UncertainParameter payloadMassParameter(const PayloadSpec& s) {
  UncertainParameter p;
  p.name = "payload[" + s.frame + "].mass";
  p.lo = s.lo;
  p.hi = s.hi;
  p.nominal = std::isnan(s.nominal) ? 0.5 * (s.lo + s.hi) : s.nominal;
  return p;
}

// A payload's offset box: one parameter per axis (x, y, z).
std::array<UncertainParameter, 3> payloadOffsetParameters(const PayloadSpec& s) {
  std::array<UncertainParameter, 3> out;
  for (int a = 0; a < 3; ++a) {
    UncertainParameter& q = out[static_cast<std::size_t>(a)];
    q.name = "payload[" + s.frame + "].offset." + "xyz"[a];
    q.lo = s.offset_lo[a];
    q.hi = s.offset_hi[a];
    q.nominal = s.offset[a];
    q.offset_axis = a;
  }
  return out;
}

}  // namespace

// Payloads and mass scales resolved against the model (a frame, a body's first link); model_
// becomes the model at the nominal values, base_model_ keeps the URDF's.
void Problem::resolveUncertain() {
  base_model_ = model_;
  const UncertainSpec& u = spec_.uncertain;
  for (const MassScaleSpec& s : u.mass_scales) {
    const int body = massScaleBody(*model_, s, spec_.robot.urdf);
    for (const ParameterEffect& e : effects_) {
      if (!e.payload && !e.axis && e.body == body)
        fail(s.where, "a second mass scale of body '" + s.link + "'");
    }
    if (!(model_->body(body).inertia.mass > 0.0)) {
      fail(s.where, "body '" + s.link + "' is massless: scaling its mass changes nothing");
    }
    uncertain_.push_back(massScaleParameter(s));
    effects_.push_back({body, false, Eigen::Vector3d::Zero()});
  }
  for (const PayloadSpec& s : u.payloads) {
    const Frame& frame = model_->frame(resolveFrame(s.frame, s.where));
    uncertain_.push_back(payloadMassParameter(s));
    ParameterEffect effect{frame.body, true,
                           frame.placement.rotation * s.offset + frame.placement.translation};
    effect.rotation = frame.placement.rotation;
    effect.translation = frame.placement.translation;
    if (!s.offset_box) {
      effects_.push_back(effect);
      continue;
    }
    for (const auto& q : uncertain_) {
      if (q.offset_axis >= 0) {
        fail(s.where,
             "a second payload with an offset box: at most one (the rows are certified with "
             "Taylor models in t and its offset)");
      }
    }
    for (int a = 0; a < 3; ++a) {
      effect.offset_param[static_cast<std::size_t>(a)] = static_cast<int>(uncertain_.size()) + a;
    }
    effects_.push_back(effect);
    for (const UncertainParameter& q : payloadOffsetParameters(s)) uncertain_.push_back(q);
    for (int a = 0; a < 3; ++a) {
      ParameterEffect axis{frame.body, false, Eigen::Vector3d::Zero()};
      axis.axis = true;
      effects_.push_back(axis);
    }
  }
  int ranged = 0;
  for (const auto& p : uncertain_) ranged += p.lo < p.hi ? 1 : 0;
  if (ranged > kMaxRangedParameters) {
    fail(u.where, std::to_string(ranged) + " parameters with a range: at most " +
                      std::to_string(kMaxRangedParameters) +
                      " (the certificate takes 2^p corners)");
  }
  if (uncertain_.empty()) return;
  std::vector<double> nominal;
  for (const auto& p : uncertain_) nominal.push_back(p.nominal);
  try {
    model_ = modelAt(nominal);
  } catch (const std::invalid_argument& e) {  // a payload the model's inertias cannot take
    fail(u.where, std::string("the nominal model cannot be built: ") + e.what());
  }
}

// The inertias at `values`: each scaled body's inertia times its scale, then each payload's point
// mass added to its body (Inertia::operator+, the parallel-axis theorem, as the URDF's fixed
// links are merged). The spatial inertias (m, m c, I_o) are affine in every parameter jointly.
std::shared_ptr<const Model> Problem::modelAt(const std::vector<double>& values) const {
  if (values.size() != uncertain_.size()) {
    throw std::invalid_argument("Problem::modelAt: " + std::to_string(values.size()) +
                                " values for " + std::to_string(uncertain_.size()) +
                                " uncertain parameters");
  }
  Model m = *base_model_;
  for (std::size_t i = 0; i < effects_.size(); ++i) {
    const ParameterEffect& e = effects_[i];
    const double v = values[i];
    if (!(v >= uncertain_[i].lo && v <= uncertain_[i].hi)) {
      throw std::invalid_argument("Problem::modelAt: " + uncertain_[i].name + " = " +
                                  shortNumber(v) + " is outside its range [" +
                                  shortNumber(uncertain_[i].lo) + ", " +
                                  shortNumber(uncertain_[i].hi) + "]");
    }
    if (e.payload || e.axis) continue;
    Inertia in = m.body(e.body).inertia;
    in.mass *= v;
    in.rotational *= v;
    m.setBodyInertia(e.body, in);
  }
  for (std::size_t i = 0; i < effects_.size(); ++i) {
    const ParameterEffect& e = effects_[i];
    if (!e.payload) continue;
    Inertia point;
    point.mass = values[i];
    point.com = e.com;
    if (e.offset_param[0] >= 0) {  // the offset box's axes: the point rotation * c + translation
      Eigen::Vector3d c;
      for (int a = 0; a < 3; ++a)
        c[a] = values[static_cast<std::size_t>(e.offset_param[static_cast<std::size_t>(a)])];
      point.com = e.rotation * c + e.translation;
    }
    m.setBodyInertia(e.body, m.body(e.body).inertia + point);
  }
  return std::make_shared<const Model>(std::move(m));
}

int Problem::numCorners() const {
  int ranged = 0;
  for (const auto& p : uncertain_) ranged += p.lo < p.hi ? 1 : 0;
  return 1 << ranged;
}

std::vector<double> Problem::cornerValues(int corner) const {
  if (corner < 0 || corner >= numCorners())
    throw std::invalid_argument("Problem::cornerValues: no corner " + std::to_string(corner));
  std::vector<double> v;
  int bit = 0;
  for (const auto& p : uncertain_) {
    if (p.lo < p.hi) {
      v.push_back((corner >> bit) & 1 ? p.hi : p.lo);
      ++bit;
    } else {
      v.push_back(p.lo);
    }
  }
  return v;
}

std::string Problem::cornerName(int corner) const {
  const std::vector<double> v = cornerValues(corner);
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s += ", ";
    s += uncertain_[i].name;
    s += '=';
    s += shortNumber(v[i]);
  }
  return s;
}

Problem Problem::atParameters(const std::vector<double>& values) const {
  Problem p = *this;
  p.model_ = modelAt(values);
  for (std::size_t i = 0; i < values.size(); ++i) {
    p.uncertain_[i].lo = p.uncertain_[i].hi = p.uncertain_[i].nominal = values[i];
  }
  return p;
}

std::vector<double> Problem::parseParameterValues(const std::string& text,
                                                  const std::string& what) const {
  std::vector<double> values;
  for (const auto& p : uncertain_) values.push_back(p.nominal);
  std::size_t at = 0;
  const auto trim = [](std::string s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find(',', at), text.size());
    const std::string entry = trim(text.substr(at, end - at));
    at = end + 1;
    if (entry.empty()) {
      if (end >= text.size()) break;
      throw std::invalid_argument(what + ": an empty entry in '" + text + "'");
    }
    const auto eq = entry.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument(what + ": expected NAME=VALUE, got '" + entry + "'");
    const std::string name = trim(entry.substr(0, eq)), number = trim(entry.substr(eq + 1));
    std::size_t i = 0;
    while (i < uncertain_.size() && uncertain_[i].name != name) ++i;
    if (i == uncertain_.size()) {
      std::string names;
      for (const auto& p : uncertain_) {
        if (!names.empty()) names += ", ";
        names += p.name;
      }
      throw std::invalid_argument(what + ": unknown parameter '" + name +
                                  "' (the problem's: " + (names.empty() ? "none" : names) + ")");
    }
    double v = 0.0;
    try {
      std::size_t used = 0;
      v = std::stod(number, &used);
      if (used != number.size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw std::invalid_argument(what + ": expected a number for '" + name + "', got '" + number +
                                  "'");
    }
    const UncertainParameter& p = uncertain_[i];
    if (!(v >= p.lo && v <= p.hi)) {
      throw std::invalid_argument(what + ": " + name + " = " + number + " is outside its range [" +
                                  shortNumber(p.lo) + ", " + shortNumber(p.hi) + "]");
    }
    values[i] = v;
  }
  return values;
}

Problem Problem::atCorner(int corner, bool only_dependent_rows) const {
  Problem p = *this;
  p.model_ = modelAt(cornerValues(corner));
  if (only_dependent_rows) {
    std::vector<Row> kept;
    for (Row r : rows_) {
      if (!dependsOnParameters(r.type)) continue;
      r.name += " @{" + cornerName(corner) + "}";
      kept.push_back(std::move(r));
    }
    p.rows_ = std::move(kept);
    // Feasibility rows only: the objective stays the nominal problem's.
    p.objective_joints_.clear();
    p.wrench_factors_.clear();
  }
  return p;
}

// Friction ranges: each names a contact of the problem, and the contact's declared mu lies in the
// range (its friction rows prove the range's least mu: frictionCoefficient).
void Problem::checkFrictionRanges() const {
  for (const FrictionRangeSpec& s : spec_.uncertain.frictions) {
    std::string range = "[";
    range += shortNumber(s.lo);
    range += ", ";
    range += shortNumber(s.hi);
    range += ']';
    bool found = false;
    const ContactSpec& root = spec_.constraints.contact;
    if (root.enabled && s.contact == root.frame) {
      found = true;
      if (!(root.friction >= s.lo && root.friction <= s.hi)) {
        fail(s.where, "the friction range " + range + " of contact '" + s.contact +
                          "' must contain its coefficient constraints.contact.friction (" +
                          shortNumber(root.friction) + ")");
      }
    }
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      if (contactName(static_cast<int>(c)) != s.contact) continue;
      found = true;
      const ExtraContactSpec& cs = spec_.contacts[static_cast<std::size_t>(contacts_[c].index)];
      if (!(cs.friction >= s.lo && cs.friction <= s.hi)) {
        fail(s.where, "the friction range " + range + " of contact '" + s.contact +
                          "' must contain its coefficient mu (" + shortNumber(cs.friction) + ")");
      }
    }
    if (!found) {
      std::string names = root.enabled ? root.frame : "";
      for (std::size_t c = 0; c < contacts_.size(); ++c) {
        if (!names.empty()) names += ", ";
        names += contactName(static_cast<int>(c));
      }
      fail(s.where, "unknown contact '" + s.contact +
                        "' (the problem's contacts: " + (names.empty() ? "none" : names) + ")");
    }
  }
}

}  // namespace sipline::sip
