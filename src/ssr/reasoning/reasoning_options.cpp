// SPDX-License-Identifier: Apache-2.0
#include "ssr/reasoning/reasoning_options.hpp"

#include <cmath>

namespace ssr::reasoning {

void read_reasoning_options(ConfigReader& r, ReasoningOptions& o) {
  r.get("backend", o.backend);
  r.get("llm_url", o.llm_url);
  r.get("llm_model", o.llm_model);
  r.get("temperature", o.temperature);
  r.get("connect_timeout_s", o.connect_timeout_s);
  r.get("total_timeout_s", o.total_timeout_s);
  r.get("max_retries", o.max_retries);
  r.get("cache_capacity", o.cache_capacity);
  r.get("cache_ttl_hours", o.cache_ttl_hours);
  r.get("cache_file", o.cache_file);
  r.get("knowledge_dir", o.knowledge_dir);
  r.get("api_key_env", o.api_key_env);
  r.get("max_labels_per_request", o.max_labels_per_request);
  r.get("retry_backoff_s", o.retry_backoff_s);
  r.get("json_mode", o.json_mode);
  r.get("breaker_failures", o.breaker_failures);
  r.get("breaker_cooldown_s", o.breaker_cooldown_s);
  r.get("llm_mode", o.llm_mode);
}

bool reasoning_options_valid(const ReasoningOptions& o, std::string* error) {
  auto bad = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (o.backend != "kb" && o.backend != "openai") return bad("backend: \"" + o.backend + "\" is not one of kb, openai");
  if (o.cache_capacity == 0) return bad("cache_capacity: must be > 0");
  if (!positive(o.cache_ttl_hours)) return bad("cache_ttl_hours: must be > 0, got " + std::to_string(o.cache_ttl_hours));
  if (!(std::isfinite(o.temperature) && o.temperature >= 0 && o.temperature <= 2))
    return bad("temperature: must be in [0, 2], got " + std::to_string(o.temperature));
  if (!positive(o.connect_timeout_s)) return bad("connect_timeout_s: must be > 0");
  if (!positive(o.total_timeout_s)) return bad("total_timeout_s: must be > 0");
  if (o.max_retries < 0) return bad("max_retries: must be >= 0, got " + std::to_string(o.max_retries));
  if (o.max_labels_per_request == 0) return bad("max_labels_per_request: must be > 0");
  if (!(std::isfinite(o.retry_backoff_s) && o.retry_backoff_s >= 0)) return bad("retry_backoff_s: must be >= 0");
  if (o.breaker_failures < 1) return bad("breaker_failures: must be >= 1");
  if (!(std::isfinite(o.breaker_cooldown_s) && o.breaker_cooldown_s >= 0)) return bad("breaker_cooldown_s: must be >= 0");
  if (o.llm_mode != "sync" && o.llm_mode != "async") return bad("llm_mode: \"" + o.llm_mode + "\" is not one of sync, async");
  return true;
}

}  // namespace ssr::reasoning
