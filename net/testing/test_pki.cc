#include "net/testing/test_pki.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace coral::net::testing {
namespace {

void run(const std::string& command, const std::string& what) {
  core::require(std::system((command + " >/dev/null 2>&1").c_str()) == 0,
                what + " failed: " + command, "install openssl with scripts/setup");
}

const std::string kKey = "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes ";

}  // namespace

void make_test_pki(const std::string& dir) {
  const std::string ssl = "openssl ";
  const std::string names = dir + "/names.ext";
  {
    std::ofstream ext(names);
    ext << "subjectAltName=IP:127.0.0.1,DNS:localhost\n";
  }
  for (const char* ca : {"ca", "other-ca"})
    run(ssl + "req -x509 " + kKey + "-days 1 -subj /CN=coral-test-" + ca + " -keyout " + dir + "/" +
            ca + ".key -out " + dir + "/" + ca + ".crt",
        "making a test CA");
  for (const char* who : {"server", "client"}) {
    const std::string base = dir + "/" + who;
    run(ssl + "req " + kKey + "-subj /CN=" + who + " -keyout " + base + ".key -out " + base +
            ".csr",
        "making a test certificate request");
    run(ssl + "x509 -req -in " + base + ".csr -CA " + dir + "/ca.crt -CAkey " + dir +
            "/ca.key -CAcreateserial -days 1 -out " + base + ".crt -extfile " + names,
        "signing a test certificate");
  }
  for (const char* who : {"friend", "stranger"})
    run(ssl + "req -x509 " + kKey + "-days 1 -subj /CN=" + who +
            " -addext subjectAltName=IP:127.0.0.1,DNS:localhost -keyout " + dir + "/" + who +
            ".key -out " + dir + "/" + who + ".crt",
        "making a self-signed test certificate");
}

TestPki::TestPki() {
  std::string pattern = (std::filesystem::temp_directory_path() / "coral-pki-XXXXXX").string();
  core::require(::mkdtemp(pattern.data()) != nullptr, "cannot create a temporary directory");
  dir_ = pattern;
  make_test_pki(dir_);
}

TestPki::~TestPki() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

}  // namespace coral::net::testing
