#pragma once
/// \file
/// For tests and benchmarks: a throw-away PKI made with the `openssl` command (EC P-256 keys,
/// valid for a day), in a folder the caller owns.
///
/// Files (`.crt` PEM certificate, `.key` PEM key):
/// - `ca`, `other-ca`: two unrelated self-signed CAs;
/// - `server`: signed by `ca`, for 127.0.0.1 and localhost (subjectAltName), CN=server;
/// - `client`: signed by `ca`, also for 127.0.0.1 and localhost (a platform's certificate is
///   both its ACC's and its sender's), CN=client;
/// - `friend`, `stranger`: self-signed, for 127.0.0.1 and localhost, CN=friend / CN=stranger
///   (a friend list holds `friend.crt`; `stranger` is on no list and signed by no CA).

#include <string>

namespace coral::net::testing {

/// Makes the files above in `dir` (which must exist); throws core::Error when openssl fails.
void make_test_pki(const std::string& dir);

/// The files above in a temporary folder of its own, removed with it.
class TestPki {
 public:
  TestPki();
  ~TestPki();
  TestPki(const TestPki&) = delete;
  TestPki& operator=(const TestPki&) = delete;
  /// `dir/NAME.crt`.
  std::string crt(const std::string& name) const { return dir_ + "/" + name + ".crt"; }
  /// `dir/NAME.key`.
  std::string key(const std::string& name) const { return dir_ + "/" + name + ".key"; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

}  // namespace coral::net::testing
