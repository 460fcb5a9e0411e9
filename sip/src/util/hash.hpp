// SHA-256 of bytes, as 64 hex digits (private to sip; OpenSSL's libcrypto): the problem hash and
// the motion digest of solution and certificate files. Cryptographic: two files with the same
// digest are the same bytes (no collision of SHA-256 is known), so a digest binds a certificate
// to one motion and one problem (docs/certificate-format.md, "Trust model").
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace sipline::sip::detail {

// The number of hex digits of a digest (a 16-digit one is the FNV-1a of sipline before SHA-256).
inline constexpr std::size_t kDigestHexDigits = 64;

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  Sha256& add(std::string_view bytes);
  // The bytes of a double, as stored (so -0.0 and 0.0, or two NaNs, differ as in the file).
  Sha256& add(double v) {
    return add(std::string_view(reinterpret_cast<const char*>(&v), sizeof v));
  }
  // The digest of the bytes added so far, lower-case hex (the object can take no more bytes).
  std::string hex();

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
};

// Whether `digest` has the form of an FNV-1a digest of an older sipline (1 to 16 hex digits):
// such a file must be made again (re-plan or re-certify), it binds nothing.
bool isLegacyDigest(std::string_view digest);

}  // namespace sipline::sip::detail
