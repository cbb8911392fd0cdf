#include "web/login.h"

#include <openssl/crypto.h>
#include <openssl/rand.h>

#include <algorithm>
#include <fstream>

#include "core/error.h"
#include "core/markup.h"

namespace coral::web {

namespace {

constexpr const char* kCookie = "coral_session";

std::string random_id() {
  unsigned char bytes[16];
  core::require(RAND_bytes(bytes, sizeof bytes) == 1, "no random bytes for a session id");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string id;
  for (unsigned char b : bytes) {
    id += kHex[b >> 4];
    id += kHex[b & 15];
  }
  return id;
}

}  // namespace

std::string address_ip(const std::string& remote) {
  const auto colon = remote.rfind(':');
  return colon == std::string::npos ? remote : remote.substr(0, colon);
}

Login::Login(LoginOptions options) : options_(std::move(options)) {
  core::require(!options_.token.empty(), "the dashboard's login needs a token");
}

std::string Login::read_token_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw core::Error("cannot read the dashboard's token file " + path.string(),
                      "give a file whose first line is the token (e.g. `openssl rand -hex 16 > " +
                          path.string() + "; chmod 600 " + path.string() + "`)");
  std::string line;
  std::getline(in, line);
  const auto first = line.find_first_not_of(" \t\r\n");
  const auto last = line.find_last_not_of(" \t\r\n");
  const std::string token = first == std::string::npos ? "" : line.substr(first, last - first + 1);
  if (token.size() < 8)
    throw core::Error("the token in " + path.string() + " has " + std::to_string(token.size()) +
                          " characters; at least 8 are needed",
                      "put a longer token on its first line (`openssl rand -hex 16`)");
  return token;
}

bool Login::token_matches(std::string_view given) const {
  const std::string& token = options_.token;
  // Constant time over the token's length, whatever is given.
  std::string padded(given.substr(0, token.size()));
  padded.resize(token.size(), '\0');
  const bool same = CRYPTO_memcmp(padded.data(), token.data(), token.size()) == 0;
  return same && given.size() == token.size();
}

std::string Login::session_of(const net::HttpRequest& request) const {
  std::string_view cookies = request.header("Cookie");
  while (!cookies.empty()) {
    const auto end = cookies.find(';');
    std::string_view pair = cookies.substr(0, end);
    while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
    const auto eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == kCookie)
      return std::string(pair.substr(eq + 1));
    if (end == std::string_view::npos) break;
    cookies.remove_prefix(end + 1);
  }
  return "";
}

bool Login::admits(const net::HttpRequest& request) {
  const std::string_view authorization = request.header("Authorization");
  if (authorization.rfind("Bearer ", 0) == 0 && token_matches(authorization.substr(7))) return true;
  const std::string id = session_of(request);
  if (id.empty()) return false;
  std::lock_guard lock(mutex_);
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) return false;
  if (Clock::now() > it->second) {
    sessions_.erase(it);
    return false;
  }
  return true;
}

void Login::forget_old(Clock::time_point now) {
  for (auto it = addresses_.begin(); it != addresses_.end();) {
    auto& f = it->second.failures;
    while (!f.empty() && now - f.front() > options_.failure_window) f.pop_front();
    it = f.empty() && now >= it->second.next_try ? addresses_.erase(it) : std::next(it);
  }
  for (auto it = sessions_.begin(); it != sessions_.end();)
    it = now > it->second ? sessions_.erase(it) : std::next(it);
}

net::HttpResponse Login::log_in(const net::HttpRequest& request) {
  const auto now = Clock::now();
  const std::string ip = address_ip(request.remote);
  std::lock_guard lock(mutex_);
  if (addresses_.size() > 4096 || sessions_.size() >= options_.max_sessions) forget_old(now);
  Address& address = addresses_[ip];
  if (now < address.next_try) {
    ++throttled_;
    const auto wait = std::chrono::ceil<std::chrono::seconds>(address.next_try - now).count();
    auto r = page(429, "Too many failed logins from " + ip + ": try again in " +
                           std::to_string(wait) + " s.");
    r.headers.emplace_back("Retry-After", std::to_string(wait));
    return r;
  }
  std::string token;
  try {
    for (const auto& [name, value] : net::parse_query(request.body))
      if (name == "token") token = value;
  } catch (const core::Error&) {
  }
  if (!token_matches(token)) {
    ++failures_;
    auto& f = address.failures;
    while (!f.empty() && now - f.front() > options_.failure_window) f.pop_front();
    f.push_back(now);
    const int n = static_cast<int>(f.size());
    const auto delay = std::min<std::chrono::milliseconds>(
        options_.first_delay * (1LL << std::min(n - 1, 20)), std::chrono::minutes(1));
    address.next_try =
        n >= options_.max_failures ? f.front() + options_.failure_window : now + delay;
    return page(401, "That is not the token.");
  }
  address.failures.clear();
  if (sessions_.size() >= options_.max_sessions) {  // the one that expires first goes
    sessions_.erase(
        std::min_element(sessions_.begin(), sessions_.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; }));
  }
  const std::string id = random_id();
  sessions_[id] = now + options_.session_lifetime;
  net::HttpResponse r;
  r.status = 303;
  r.headers.emplace_back("Location", "/");
  r.headers.emplace_back("Set-Cookie", std::string(kCookie) + "=" + id +
                                           "; Path=/; HttpOnly; SameSite=Strict" +
                                           (options_.secure_cookie ? "; Secure" : ""));
  return r;
}

net::HttpResponse Login::log_out(const net::HttpRequest& request) {
  const std::string id = session_of(request);
  {
    std::lock_guard lock(mutex_);
    sessions_.erase(id);
  }
  net::HttpResponse r;
  r.status = 303;
  r.headers.emplace_back("Location", "/");
  r.headers.emplace_back("Set-Cookie", std::string(kCookie) + "=; Path=/; Max-Age=0");
  return r;
}

net::HttpResponse Login::page(int status, const std::string& message) {
  net::HttpResponse r;
  r.status = status;
  r.content_type = "text/html; charset=utf-8";
  r.headers.emplace_back("Cache-Control", "no-store");
  r.body = R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>coral — log in</title>
<style>body{font:15px system-ui,sans-serif;background:#10151c;color:#e6edf3;display:grid;
place-items:center;height:100vh;margin:0}form{background:#18202b;padding:2em;border-radius:8px;
display:grid;gap:.8em;min-width:20em}input,button{font:inherit;padding:.5em}
#login-error{color:#ff7b72;margin:0}</style></head>
<body><form id="login" method="post" action="/login">
<h1>coral dashboard</h1>
<label for="token">Token</label>
<input id="token" name="token" type="password" autocomplete="current-password" autofocus required>
<button type="submit">Log in</button>
)" +
           (message.empty() ? std::string()
                            : "<p id=\"login-error\">" + core::escape_markup(message) + "</p>\n") +
           "</form></body></html>\n";
  return r;
}

net::HttpResponse Login::unauthorized() {
  auto r = net::HttpResponse::text(
      401, "log in first: POST /login with the token, or send Authorization: Bearer TOKEN");
  r.headers.emplace_back("WWW-Authenticate", "Bearer realm=\"coral dashboard\"");
  return r;
}

std::uint64_t Login::failures() const {
  std::lock_guard lock(mutex_);
  return failures_;
}

std::uint64_t Login::throttled() const {
  std::lock_guard lock(mutex_);
  return throttled_;
}

}  // namespace coral::web
