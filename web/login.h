#pragma once
/// \file
/// The dashboard's door (issue 33, part 4): a token (or password) read from a file, never from
/// the command line, that the page, the event stream and every API route ask for.
///
/// Contract:
/// - A request is admitted with a live session cookie (`coral_session`, HttpOnly, SameSite=Strict,
///   Secure over TLS; random 128-bit ids, valid `session_lifetime`), or with the header
///   `Authorization: Bearer TOKEN` (scripts, curl). The token is compared in constant time.
/// - `POST /login` with the form field `token` opens a session and redirects to `/` (303); a wrong
///   token answers the login page again, 401, saying so. `POST /logout` ends the session.
/// - Failed logins are slowed down and limited per client address (IP): after the n-th failure
///   within `failure_window` the address may try again only `first_delay` × 2^(n−1) later (at
///   most a minute), and after `max_failures` not before the window has passed; a try before its
///   time is answered 429 with Retry-After and its token is not even looked at — no handler
///   thread ever waits, and a guesser gets a handful of tries an hour.
/// - Sessions are viewers: the dashboard only shows (it gives no orders); a route that changes
///   anything would have to ask for a role a session does not have today.

#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

#include "net/http_server.h"

namespace coral::web {

struct LoginOptions {
  std::string token;  ///< the secret (read_token_file)
  std::chrono::seconds session_lifetime{12 * 3600};
  std::chrono::seconds failure_window{600};
  int max_failures = 10;
  std::chrono::milliseconds first_delay{1000};
  bool secure_cookie = false;  ///< over TLS: the cookie is never sent over plain HTTP
  std::size_t max_sessions = 1024;
};

class Login {
 public:
  explicit Login(LoginOptions options);

  /// Reads the token of `path`: its first line, without surrounding white space. Throws
  /// core::Error naming the file when it cannot be read or the token is shorter than 8
  /// characters.
  static std::string read_token_file(const std::filesystem::path& path);

  /// Whether `request` carries a live session or the bearer token. Thread-safe.
  bool admits(const net::HttpRequest& request);
  /// POST /login. Thread-safe.
  net::HttpResponse log_in(const net::HttpRequest& request);
  /// POST /logout. Thread-safe.
  net::HttpResponse log_out(const net::HttpRequest& request);
  /// The login page, with `message` (empty: none).
  static net::HttpResponse page(int status, const std::string& message);
  /// The answer to an API or event-stream request without a session (401).
  static net::HttpResponse unauthorized();

  std::uint64_t failures() const;
  std::uint64_t throttled() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Address {
    std::deque<Clock::time_point> failures;  // within the window
    Clock::time_point next_try{};
  };
  bool token_matches(std::string_view given) const;
  std::string session_of(const net::HttpRequest& request) const;
  void forget_old(Clock::time_point now);

  LoginOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, Clock::time_point> sessions_;  // id → expiry
  std::map<std::string, Address> addresses_;
  std::uint64_t failures_ = 0, throttled_ = 0;
};

/// The IP of "ip:port" (the server's HttpRequest::remote).
std::string address_ip(const std::string& remote);

}  // namespace coral::web
