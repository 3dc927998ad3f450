// SPDX-License-Identifier: Apache-2.0
#pragma once
// Test doubles for the openai backend: a local OpenAI-compatible server on 127.0.0.1 (cpp-httplib,
// any free port, own thread, stopped on destruction) and fake fallback parser/scorer.
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssr/core/error.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::reasoning::testing {

struct RecordedRequest {
  nlohmann::json body;
  std::string authorization;
};

/// What the server does for one request: HTTP status and body (or sleep first).
struct CannedResponse {
  int status = 200;
  std::string body;
  double delay_s = 0;
};

/// Wraps `content` as a chat-completions response with a usage block.
inline std::string completion(const std::string& content, int prompt_tokens = 11, int completion_tokens = 7) {
  nlohmann::json j = {{"id", "test"},
                      {"object", "chat.completion"},
                      {"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}}}},
                      {"usage", {{"prompt_tokens", prompt_tokens}, {"completion_tokens", completion_tokens}}}};
  return j.dump();
}

class LocalLlmServer {
 public:
  using Handler = std::function<CannedResponse(const nlohmann::json& body, int request_index)>;

  explicit LocalLlmServer(Handler handler) : handler_(std::move(handler)) {
    server_.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      int index = 0;
      nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
      {
        std::lock_guard lock(mutex_);
        index = static_cast<int>(requests_.size());
        requests_.push_back({body, req.get_header_value("Authorization")});
      }
      const CannedResponse r = handler_(body, index);
      // Sleep in slices so stopping the server never waits for a long "slow server" delay.
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(r.delay_s);
      while (!stopping_ && std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      res.status = r.status;
      res.set_content(r.body, "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~LocalLlmServer() { stop(); }

  void stop() {
    stopping_ = true;
    server_.stop();
    if (thread_.joinable()) thread_.join();
  }
  int port() const { return port_; }
  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  std::vector<RecordedRequest> requests() const {
    std::lock_guard lock(mutex_);
    return requests_;
  }

 private:
  Handler handler_;
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mutex_;
  std::vector<RecordedRequest> requests_;
};

/// A port on 127.0.0.1 that nothing listens on (a server bound it, then closed it).
inline int closed_port() {
  LocalLlmServer s([](const nlohmann::json&, int) { return CannedResponse{}; });
  const int port = s.port();
  s.stop();
  return port;
}

/// Knows chair, sofa (also "couch"), bed, toilet; throws ssr::Error otherwise.
class FakeParser final : public InstructionParser {
 public:
  explicit FakeParser(std::vector<std::string> known = {}) : known_(std::move(known)) {}
  Goal parse(std::string_view instruction) override {
    ++calls;
    const std::string s(instruction);
    for (const auto& [word, category] : kWords) {
      if (s.find(word) != std::string::npos) return Goal{category, s};
    }
    throw Error("no known object in \"" + s + "\"");
  }
  std::vector<std::string> known_categories() const override { return known_; }
  int calls = 0;

 private:
  inline static const std::vector<std::pair<std::string, std::string>> kWords = {
      {"chair", "chair"}, {"couch", "sofa"}, {"sofa", "sofa"}, {"bed", "bed"}, {"toilet", "toilet"}};
  std::vector<std::string> known_;
};

/// "wall" is meaningless; every other label scores kFallbackScore.
class FakeScorer final : public RelevanceScorer {
 public:
  static constexpr double kFallbackScore = 0.05;
  std::vector<Relevance> score(std::string_view, const std::vector<std::string>& labels) override {
    std::vector<Relevance> out;
    for (const auto& l : labels) {
      if (l == "wall") out.push_back({l, std::nullopt, "meaningless"});
      else out.push_back({l, kFallbackScore, "fake"});
    }
    return out;
  }
};

/// Options of an openai backend on the local test server: no API key, the given timeouts and
/// retries (a short retry backoff).
inline ReasoningOptions local_llm_options(const std::string& url, double connect_timeout_s, double total_timeout_s,
                                          int max_retries) {
  ReasoningOptions o;
  o.backend = "openai";
  o.llm_url = url;
  o.llm_model = "test-model";
  o.connect_timeout_s = connect_timeout_s;
  o.total_timeout_s = total_timeout_s;
  o.max_retries = max_retries;
  o.retry_backoff_s = 0.01;
  o.api_key_env = "SSR_TEST_NO_SUCH_KEY_VARIABLE";
  return o;
}

}  // namespace ssr::reasoning::testing
