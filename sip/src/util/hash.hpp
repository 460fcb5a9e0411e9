// FNV-1a (64 bit) of bytes, as 16 hex digits (private to sip): the problem hash and the motion
// digest of solution and certificate files. Not cryptographic: it detects a changed or edited
// file, not an adversary.
#pragma once

#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>
#include <string_view>

namespace sipline::sip::detail {

class Fnv1a {
 public:
  Fnv1a& add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      h_ ^= c;
      h_ *= 1099511628211ULL;
    }
    return *this;
  }
  // The bytes of a double, as stored (so -0.0 and 0.0, or two NaNs, differ as in the file).
  Fnv1a& add(double v) {
    return add(std::string_view(reinterpret_cast<const char*>(&v), sizeof v));
  }
  std::string hex() const {
    std::ostringstream s;
    s << std::hex << std::setw(16) << std::setfill('0') << h_;
    return s.str();
  }

 private:
  std::uint64_t h_ = 1469598103934665603ULL;
};

}  // namespace sipline::sip::detail
