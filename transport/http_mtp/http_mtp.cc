#include "transport/http_mtp/http_mtp.h"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <charconv>

#include "acl/sl_expression.h"
#include "acl/string_codec.h"
#include "core/error.h"
#include "transport/http_mtp/multipart.h"

namespace coral::transport::http_mtp {

std::string Endpoint::url() const { return "http://" + host + ":" + std::to_string(port) + "/acc"; }

Endpoint parse_endpoint(std::string_view text) {
  size_t colon = text.rfind(':');
  int port = 0;
  if (colon != std::string_view::npos && colon > 0) {
    auto digits = text.substr(colon + 1);
    auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), port);
    if (ec != std::errc() || p != digits.data() + digits.size()) port = 0;
  }
  if (port < 1 || port > 65535)
    throw core::Error("--http \"" + std::string(text) + "\" is not HOST:PORT",
                      "e.g. 127.0.0.1:7778");
  return {std::string(text.substr(0, colon)), port};
}

std::optional<std::pair<Endpoint, std::string>> parse_url(std::string_view url) {
  if (url.rfind("http://", 0) != 0) return std::nullopt;
  url.remove_prefix(7);
  size_t slash = url.find('/');
  std::string path = slash == std::string_view::npos ? "/" : std::string(url.substr(slash));
  std::string_view authority = url.substr(0, slash);
  Endpoint e;
  size_t colon = authority.rfind(':');
  e.host = std::string(authority.substr(0, colon));
  e.port = 80;
  if (colon != std::string_view::npos) {
    auto digits = authority.substr(colon + 1);
    auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), e.port);
    if (ec != std::errc() || p != digits.data() + digits.size()) return std::nullopt;
  }
  if (e.host.empty()) return std::nullopt;
  return std::make_pair(e, path);
}

// ---- sending ----

class HttpMtp::Sender : public platform::MessageTransport {
 public:
  explicit Sender(platform::Platform& platform) : platform_(platform) {
    thread_ = std::thread([this] { run(); });
  }
  ~Sender() override { stop(); }
  void stop() {
    {
      std::lock_guard lock(mutex_);
      if (stopped_) return;
      stopped_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
    clients_.clear();  // Closes the kept-alive connections, so peers need not wait them out.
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
    std::lock_guard lock(mutex_);
    if (stopped_) return {false, "the HTTP MTP is stopped"};
    queue_.push_back({message, receiver});
    cv_.notify_one();
    return {true, {}};
  }
  std::uint64_t sent() const {
    std::lock_guard lock(mutex_);
    return sent_;
  }

 private:
  struct Job {
    acl::AclMessage message;
    acl::AgentId receiver;
  };
  void run() {
    std::unique_lock lock(mutex_);
    for (;;) {
      cv_.wait(lock, [&] { return stopped_ || !queue_.empty(); });
      if (queue_.empty()) return;
      Job job = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      std::string error = post(job);
      lock.lock();
      if (error.empty()) {
        ++sent_;
      } else {
        lock.unlock();
        report_failure(job, error);
        lock.lock();
      }
    }
  }
  std::string post(const Job& job) {
    std::string error = "no http:// address";
    for (const auto& address : job.receiver.addresses) {
      auto url = parse_url(address);
      if (!url) continue;
      Envelope envelope;
      envelope.to = {job.receiver};
      envelope.from = job.message.sender;
      envelope.acl_representation = std::string(kStringRepresentation);
      std::string payload = acl::serialize_message(job.message);
      envelope.payload_length = payload.size();
      envelope.date = acl::DateTime::from_time_point(std::chrono::system_clock::now()).to_string();
      envelope.intended_receivers = {job.receiver};
      std::string boundary = "coral" + std::to_string(++boundary_counter_) + "a5f3c9";
      std::string body = build_multipart(boundary, envelope_to_xml(envelope), payload);
      std::string key = url->first.host + ":" + std::to_string(url->first.port);
      auto& client = clients_[key];
      if (!client) {
        client = std::make_unique<httplib::Client>(url->first.host, url->first.port);
        client->set_keep_alive(true);
        client->set_tcp_nodelay(true);
        client->set_connection_timeout(std::chrono::seconds(3));
        client->set_read_timeout(std::chrono::seconds(10));
      }
      httplib::Headers headers = {{"Cache-Control", "no-cache"}, {"Mime-Version", "1.0"}};
      auto result = client->Post(url->second, headers, body, content_type_for(boundary));
      if (result && result->status / 100 == 2) return {};
      error = result ? "HTTP " + std::to_string(result->status) + " from " + address
                     : "cannot reach " + address + ": " + httplib::to_string(result.error());
      if (!result) clients_.erase(key);  // Reconnect next time.
    }
    return error;
  }
  void report_failure(const Job& job, const std::string& reason) {
    spdlog::warn("http: {} for {}: {}", acl::to_string(job.message.performative),
                 job.receiver.name, reason);
    const auto& original = job.message;
    if (!original.sender || original.performative == acl::Performative::kFailure) return;
    if (!platform_.find_agent(original.sender->name)) return;
    using acl::SlExpression;
    SlExpression action =
        SlExpression::list({SlExpression::word("action"), acl::agent_id_to_sl(*original.sender),
                            SlExpression::list({SlExpression::word("ACLMessage")})});
    SlExpression error = SlExpression::list(
        {SlExpression::word("MTS-error"), acl::agent_id_to_sl(job.receiver),
         SlExpression::list({SlExpression::word("internal-error"), SlExpression::string(reason)})});
    acl::AclMessage failure(acl::Performative::kFailure);
    failure.sender = platform_.ams_aid();
    failure.receivers = {*original.sender};
    failure.content = SlExpression::list({action, error}).to_string();
    failure.language = "fipa-sl";
    failure.ontology = "FIPA-Agent-Management";
    failure.protocol = original.protocol;
    failure.conversation_id = original.conversation_id;
    failure.in_reply_to = original.reply_with;
    platform_.send(std::move(failure));
  }

  platform::Platform& platform_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  bool stopped_ = false;
  std::uint64_t sent_ = 0;
  std::uint64_t boundary_counter_ = 0;
  std::map<std::string, std::unique_ptr<httplib::Client>> clients_;
  std::thread thread_;
};

// ---- receiving ----

HttpMtp::HttpMtp(platform::Platform& platform, Endpoint endpoint)
    : platform_(platform), endpoint_(std::move(endpoint)),
      sender_(std::make_shared<Sender>(platform)) {}

HttpMtp::~HttpMtp() { stop(); }

std::shared_ptr<platform::MessageTransport> HttpMtp::transport() { return sender_; }

std::uint64_t HttpMtp::sent_count() const { return sender_->sent(); }

AccResponse HttpMtp::handle_post(std::string_view content_type, std::string_view body) {
  MultipartBody parts;
  Envelope envelope;
  acl::AclMessage message;
  try {
    std::string boundary;
    try {
      boundary = boundary_of(content_type);
    } catch (const core::Error& e) {
      return {415, e.what()};
    }
    parts = parse_multipart(boundary, body);
    envelope = parse_envelope(parts.envelope);
    if (envelope.acl_representation != kStringRepresentation)
      return {400, "acl-representation \"" + envelope.acl_representation +
                       "\" is not supported (only fipa.acl.rep.string.std)"};
    if (envelope.payload_length && *envelope.payload_length != parts.payload.size())
      return {400, "payload-length " + std::to_string(*envelope.payload_length) +
                       " does not match the " + std::to_string(parts.payload.size()) +
                       "-byte ACL part"};
    message = acl::parse_message(parts.payload);
  } catch (const std::exception& e) {
    return {400, e.what()};
  }
  const auto& targets = envelope.intended_receivers.empty() ? envelope.to
                                                            : envelope.intended_receivers;
  for (const auto& target : targets) {
    auto agent = platform_.find_agent(target.name);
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

void HttpMtp::start() {
  server_ = std::make_unique<httplib::Server>();
  server_->set_keep_alive_max_count(1000000);
  server_->set_keep_alive_timeout(5);
  server_->set_tcp_nodelay(true);
  server_->set_payload_max_length(64 << 20);
  server_->Post("/acc", [this](const httplib::Request& request, httplib::Response& response) {
    AccResponse r = handle_post(request.get_header_value("Content-Type"), request.body);
    if (r.status != 200) spdlog::warn("http: refused a POST to /acc: {}", r.message);
    response.status = r.status;
    response.set_content(r.message, "text/plain");
  });
  if (!server_->bind_to_port(endpoint_.host.c_str(), endpoint_.port))
    throw core::Error("cannot listen on " + endpoint_.host + ":" + std::to_string(endpoint_.port),
                      "is the port in use?");
  server_thread_ = std::thread([this] { server_->listen_after_bind(); });
}

void HttpMtp::stop() {
  sender_->stop();
  if (server_) server_->stop();
  if (server_thread_.joinable()) server_thread_.join();
}

}  // namespace coral::transport::http_mtp
