#include "transport/http_mtp/http_mtp.h"

#include <spdlog/spdlog.h>

#include <atomic>
#include <charconv>

#include "acl/string_codec.h"
#include "core/endpoint.h"
#include "core/error.h"
#include "transport/http_mtp/http_client.h"
#include "transport/http_mtp/multipart.h"

namespace coral::transport::http_mtp {

std::string Endpoint::url() const {
  return (tls ? "https://" : "http://") + host + ":" + std::to_string(port) + "/acc";
}

Endpoint parse_endpoint(std::string_view text) {
  core::HostPort hp = core::parse_host_port(text, 1);
  return {std::move(hp.host), hp.port};
}

acl::AgentId parse_agent_address(const std::string& text) {
  const auto comma = text.find(',');
  const std::string name = text.substr(0, comma);
  const auto at = name.find('@');
  if (name.empty() || at == 0 || at == std::string::npos || at + 1 == name.size())
    throw core::Error("\"" + text + "\" does not start with NAME@PLATFORM");
  if (comma == std::string::npos)
    throw core::Error("\"" + text +
                      "\" has no ACC URL after the name (e.g. "
                      "ping@jadeplat,http://127.0.0.1:7778/acc)");
  acl::AgentId agent(name);
  std::string rest = text.substr(comma + 1);
  while (!rest.empty()) {
    const auto next = rest.find(',');
    const std::string url = rest.substr(0, next);
    if (!parse_url(url))
      throw core::Error("\"" + url + "\" is not an http://HOST:PORT/PATH or https:// URL");
    agent.addresses.push_back(url);
    rest = next == std::string::npos ? "" : rest.substr(next + 1);
  }
  return agent;
}

std::optional<std::pair<Endpoint, std::string>> parse_url(std::string_view url) {
  Endpoint e;
  if (url.rfind("https://", 0) == 0) {
    e.tls = true;
    url.remove_prefix(8);
  } else if (url.rfind("http://", 0) == 0) {
    url.remove_prefix(7);
  } else {
    return std::nullopt;
  }
  size_t slash = url.find('/');
  std::string path = slash == std::string_view::npos ? "/" : std::string(url.substr(slash));
  std::string_view authority = url.substr(0, slash);
  size_t colon = authority.rfind(':');
  e.host = std::string(authority.substr(0, colon));
  e.port = e.tls ? 443 : 80;
  if (colon != std::string_view::npos) {
    auto digits = authority.substr(colon + 1);
    auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), e.port);
    if (ec != std::errc() || p != digits.data() + digits.size()) return std::nullopt;
  }
  if (e.host.empty()) return std::nullopt;
  return std::make_pair(e, path);
}

void use_tls(HttpMtpOptions& options, net::TlsFiles files) {
  if (!files.certificate.empty()) options.server.tls = net::TlsContext::server(files);
  files.require_peer = false;
  options.client.tls = net::TlsContext::client(files);
}

// ---- sending ----

class HttpMtp::Sender : public platform::MessageTransport {
 public:
  Sender(platform::Platform& platform, const HttpClientOptions& options,
         std::shared_ptr<platform::Permissions> permissions)
      : platform_(platform), permissions_(std::move(permissions)), client_(options) {}
  ~Sender() override { stop(); }
  void stop() {
    stopped_ = true;
    client_.stop();  // Closes the kept-alive connections, so peers need not wait them out.
  }
  std::string name() const override { return "http"; }
  bool can_reach(const acl::AgentId& receiver) const override {
    if (receiver.platform() == platform_.name()) return false;
    for (const auto& a : receiver.addresses)
      if (parse_url(a)) return true;
    return false;
  }
  platform::DeliveryResult send(const acl::AclMessage& message,
                                const acl::AgentId& receiver) override {
    if (stopped_) return {false, "the HTTP MTP is stopped"};
    if (permissions_) permissions_->opened(message);  // its answers may come back in
    auto job = std::make_shared<Job>(Job{message, receiver, 0, {}});
    post_next(std::move(job));
    return {true, {}};
  }
  std::uint64_t sent() const { return sent_.load(); }

 private:
  struct Job {
    acl::AclMessage message;
    acl::AgentId receiver;
    std::size_t address = 0;  ///< The receiver's address tried next.
    std::string errors;       ///< Why the addresses tried so far failed.
  };

  // Posts the message to the receiver's next http:// address; when none is left, the sender
  // gets the failure naming why each failed.
  void post_next(std::shared_ptr<Job> job) {
    const auto& addresses = job->receiver.addresses;
    while (job->address < addresses.size()) {
      const std::string& address = addresses[job->address++];
      auto url = parse_url(address);
      if (!url) continue;
      HttpPost post;
      post.host = url->first.host;
      post.port = url->first.port;
      post.target = url->second;
      post.tls = url->first.tls;
      post.body = encode(*job, boundary_counter_.fetch_add(1) + 1, post.headers);
      post.ordering_key = (job->message.sender ? job->message.sender->name : std::string()) + '\n' +
                          job->receiver.name;
      client_.post(std::move(post), [this, job](const HttpOutcome& outcome) {
        if (outcome.delivered) {
          ++sent_;
          return;
        }
        job->errors += (job->errors.empty() ? "" : "; ") + outcome.error;
        post_next(job);
      });
      return;
    }
    report_failure(*job, job->errors.empty() ? "no http:// or https:// address" : job->errors);
  }

  std::string encode(const Job& job, std::uint64_t id,
                     std::vector<std::pair<std::string, std::string>>& headers) const {
    Envelope envelope;
    envelope.to = {job.receiver};
    envelope.from = job.message.sender;
    envelope.acl_representation = std::string(kStringRepresentation);
    std::string payload = acl::serialize_message(job.message);
    envelope.payload_length = payload.size();
    envelope.date = acl::DateTime::from_time_point(std::chrono::system_clock::now()).to_string();
    envelope.intended_receivers = {job.receiver};
    std::string boundary = "coral" + std::to_string(id) + "a5f3c9";
    headers = {{"Content-Type", content_type_for(boundary)},
               {"Cache-Control", "no-cache"},
               {"Mime-Version", "1.0"}};
    return build_multipart(boundary, envelope_to_xml(envelope), payload);
  }

  void report_failure(const Job& job, const std::string& reason) {
    spdlog::warn("http: {} for {}: {}", acl::to_string(job.message.performative), job.receiver.name,
                 reason);
    const auto& sender = job.message.sender;
    if (sender && platform_.find_agent(sender->name))  // Only our own agents hear from our AMS.
      platform_.send_failure(job.message, job.receiver, reason);
  }

  platform::Platform& platform_;
  std::shared_ptr<platform::Permissions> permissions_;  ///< set: remembers the conversations opened
  std::atomic<bool> stopped_{false};
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<std::uint64_t> boundary_counter_{0};
  HttpClient client_;  ///< Last: stopped (its callbacks run) before the members above go.
};

// ---- receiving ----

HttpMtp::HttpMtp(platform::Platform& platform, Endpoint endpoint, HttpMtpOptions options)
    : platform_(platform),
      endpoint_(std::move(endpoint)),
      options_(options),
      sender_(std::make_shared<Sender>(platform, options.client, options.permissions)) {
  endpoint_.tls = options_.server.tls != nullptr;
}

HttpMtp::~HttpMtp() { stop(); }

std::shared_ptr<platform::MessageTransport> HttpMtp::transport() { return sender_; }

std::uint64_t HttpMtp::sent_count() const { return sender_->sent(); }

void HttpMtp::refuse(const acl::AclMessage& message, const acl::AgentId& receiver,
                     const platform::Permissions::Decision& decision) {
  spdlog::warn("ACC: refused {} from {} for {}: {}", acl::to_string(message.performative),
               message.sender ? message.sender->name : "?", receiver.name, decision.reason);
  // An answer is not answered (no refuse for a refuse), nor a message without a sender.
  using acl::Performative;
  const auto p = message.performative;
  if (!message.sender || p == Performative::kRefuse || p == Performative::kFailure ||
      p == Performative::kNotUnderstood)
    return;
  platform_.send(platform::refusal(message, receiver, decision));
}

AccResponse HttpMtp::handle_post(std::string_view content_type, std::string_view body,
                                 const std::string& subject) {
  auto read = read_acc_post(content_type, body);
  if (auto* refusal = std::get_if<AccResponse>(&read)) return *refusal;
  auto& [envelope, message] = std::get<AccPost>(read);
  const auto& targets =
      envelope.intended_receivers.empty() ? envelope.to : envelope.intended_receivers;
  for (const auto& target : targets) {
    auto agent = platform_.find_agent(target.name);
    if (agent && options_.permissions) {
      const auto decision = options_.permissions->check(message, agent->local_name(), subject);
      if (!decision.allowed) {
        refuse(message, agent->aid(), decision);
        continue;
      }
    }
    if (agent) {
      agent->deliver(message);
    } else {
      acl::AclMessage copy = message;  // The MTS routes it on or answers the AMS failure.
      copy.receivers = {target};
      platform_.send(std::move(copy));
    }
  }
  return {200, "OK"};
}

net::HttpResponse HttpMtp::serve(const net::HttpRequest& request) {
  // The origin form (`POST /acc`) and the absolute form JADE's client sends
  // (`POST http://host:port/acc`, RFC 9112 §3.2.2) both arrive as the path /acc; the authority of
  // the absolute form is not checked against Host, as a platform is often reached under several
  // names.
  if (request.path != "/acc")
    return net::HttpResponse::text(404, "no such path " + request.path + " (the ACC is at /acc)");
  if (request.method != "POST") {
    auto r = net::HttpResponse::text(405, "the ACC takes POST, not " + request.method);
    r.headers.emplace_back("Allow", "POST");
    return r;
  }
  AccResponse r = handle_post(request.header("Content-Type"), request.body, request.subject);
  if (r.status != 200)
    spdlog::warn("http: refused a POST to /acc from {}: {}", request.remote, r.message);
  // A body whose last line ends: JADE's client reads the answer by lines and never reads a body,
  // so an unterminated one would be glued to the next status line on the kept-alive connection.
  return net::HttpResponse::text(r.status, r.message + "\r\n");
}

void HttpMtp::start() {
  if (options_.server.tls && !options_.server.on_tls_failure) {
    // Why a peer could not connect (not on the friend list, no certificate…), at most one line a
    // second so that a flood of bad handshakes does not flood the log.
    options_.server.on_tls_failure = [last = std::chrono::steady_clock::time_point{},
                                      quiet = std::uint64_t{0}](const std::string& remote,
                                                                const std::string& why) mutable {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::seconds(1)) {
        ++quiet;
        return;
      }
      spdlog::warn("ACC: refused the TLS client {}: {}{}", remote, why,
                   quiet ? " (and " + std::to_string(quiet) + " more since the last line)" : "");
      last = now;
      quiet = 0;
    };
  }
  server_ = std::make_unique<net::HttpServer>(
      [this](const net::HttpRequest& request) { return serve(request); }, options_.server);
  try {
    server_->start(endpoint_.host, endpoint_.port);
  } catch (const core::Error& e) {
    server_.reset();
    throw core::Error(std::string("the ACC ") + e.what());
  }
  endpoint_.port = server_->port();  // Port 0 asked for any free one: the address names it.
  const bool loopback = core::is_loopback(endpoint_.host);
  const auto& tls = options_.server.tls;
  if (!loopback && !(tls && tls->requires_peer())) {
    spdlog::warn(
        "the ACC at {} is {} and unauthenticated: any host that reaches it can send its agents "
        "messages{}",
        address(), tls ? "HTTPS without required client certificates" : "plain HTTP",
        options_.permissions ? "; --permissions decides what they may send"
                             : " (--permissions limits who may command which agent)");
  }
}

void HttpMtp::stop() {
  sender_->stop();
  if (server_) server_->stop();
}

net::HttpServerStatistics HttpMtp::server_statistics() const {
  return server_ ? server_->statistics() : net::HttpServerStatistics{};
}

}  // namespace coral::transport::http_mtp
