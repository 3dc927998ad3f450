// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the openai parser and scorer share: the HTTP client, the LLM counters, a circuit breaker
// and warn-once bookkeeping. Thread-safe.
//
// Breaker: after `breaker_failures` consecutive calls that ended in a transport failure
// (connection refused, timeout, HTTP 5xx, after the client's own retries) the session stops
// sending for `breaker_cooldown_s` and every query goes straight to the fallback; the first call
// after the cooldown probes the server again. This keeps a dead or stalled server from costing
// (1 + max_retries) x total_timeout on every query of an episode.
#include <chrono>
#include <mutex>
#include <set>
#include <string>

#include "ssr/reasoning/llm_http.hpp"
#include "ssr/reasoning/prompt_templates.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::reasoning {

class LlmSession {
 public:
  /// Validates the openai fields of `options` (throws ssr::Error naming the field) and reads the
  /// API key from the environment variable `options.api_key_env`.
  explicit LlmSession(const ReasoningOptions& options);

  struct Reply {
    enum class Kind { kAnswer, kBadResponse, kUnavailable } kind = Kind::kUnavailable;
    std::string content;  ///< the answer text when kind == kAnswer
    std::string failure;  ///< short failure kind otherwise (for the warning)
    std::string detail;
  };
  using Deadline = std::chrono::steady_clock::time_point;
  /// The deadline of a request starting now: now + total_timeout_s.
  Deadline request_deadline() const;
  /// One chat call (with the client's retries), ending by `deadline`; never throws for server trouble.
  Reply ask(const ChatPrompt& prompt, Deadline deadline);
  /// Ends calls in flight (they answer kUnavailable "cancelled") and every later one. Thread-safe.
  void cancel() { cancelled_ = true; }

  /// An answer that could not be used (unparseable, out-of-range, unknown category).
  void count_invalid_answer(const std::string& kind, const std::string& detail);
  /// `queries` queries answered by the fallback because of `kind`; warns once per kind.
  void count_fallback(std::int64_t queries, const std::string& kind, const std::string& detail);

  ReasoningStats stats() const;
  const ReasoningOptions& options() const { return options_; }

 private:
  void warn_once(const std::string& kind, const std::string& detail);

  ReasoningOptions options_;
  LlmHttpClient client_;
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  ReasoningStats stats_;
  std::set<std::string> warned_;
  int consecutive_transport_failures_ = 0;
  std::chrono::steady_clock::time_point breaker_open_until_{};
};

}  // namespace ssr::reasoning
