// SPDX-License-Identifier: Apache-2.0
#pragma once
// The "openai" reasoning backend: any OpenAI-compatible chat-completions server (llama.cpp's
// llama-server, Ollama, vLLM, OpenAI). Every query that the LLM cannot answer (server down, slow,
// HTTP error, invalid answer after one retry, unknown category) is answered by the fallback
// (normally the `kb` backend) and counted in stats(): the episode goes on, never a crash or hang.
#include <functional>
#include <memory>
#include <string_view>

#include "ssr/reasoning/reasoner.hpp"

namespace ssr::reasoning {

/// Relevance::reason of a label the fallback answered because the LLM could not ("llm: " otherwise).
/// Callers that persist answers can use it to avoid storing fallback answers as LLM answers.
inline constexpr std::string_view kFallbackReasonPrefix = "fallback: ";

struct OpenAiBackend {
  std::shared_ptr<InstructionParser> parser;
  std::shared_ptr<RelevanceScorer> scorer;
  std::function<ReasoningStats()> stats;  ///< LLM counters (requests, failures, fallbacks, tokens, latency)
  std::function<void()> cancel;           ///< ends calls in flight and refuses new ones (shutdown)
};

/// Builds the parser and scorer. `fallback_parser` also canonicalises the LLM's category (an answer
/// the fallback does not accept is treated as a failure). Throws ssr::Error on invalid options or
/// null fallbacks; never contacts the server here.
OpenAiBackend make_openai_backend(const ReasoningOptions& options,
                                  std::shared_ptr<InstructionParser> fallback_parser,
                                  std::shared_ptr<RelevanceScorer> fallback_scorer);

}  // namespace ssr::reasoning
