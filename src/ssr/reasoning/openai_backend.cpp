// SPDX-License-Identifier: Apache-2.0
#include "ssr/reasoning/openai_backend.hpp"

#include <algorithm>
#include <map>

#include "ssr/core/error.hpp"
#include "ssr/reasoning/llm_answer.hpp"
#include "ssr/reasoning/llm_session.hpp"
#include "ssr/reasoning/prompt_templates.hpp"

namespace ssr::reasoning {
namespace {

// An answer that fails validation is asked once more (brief: "retried once"), then the fallback answers.
constexpr int kAnswerAttempts = 2;
constexpr std::string_view kNoCategory = "none";
// Reasons end up in tables and caches; a chatty model's essay is cut to a short explanation.
constexpr std::size_t kMaxReasonChars = 160;

class OpenAiParser final : public InstructionParser {
 public:
  OpenAiParser(std::shared_ptr<LlmSession> session, std::shared_ptr<InstructionParser> fallback)
      : session_(std::move(session)), fallback_(std::move(fallback)) {}

  Goal parse(std::string_view instruction) override {
    const std::vector<std::string> known = fallback_->known_categories();
    const ChatPrompt prompt = render_parse_prompt(instruction, known);
    const LlmSession::Deadline deadline = session_->request_deadline();  // the whole parse, re-asks included
    std::string why = "no answer";
    std::string detail;
    for (int attempt = 0; attempt < kAnswerAttempts; ++attempt) {
      const LlmSession::Reply reply = session_->ask(prompt, deadline);
      if (reply.kind == LlmSession::Reply::Kind::kUnavailable) {
        why = reply.failure;
        detail = reply.detail;
        break;
      }
      const auto category = reply.kind == LlmSession::Reply::Kind::kAnswer ? read_category_answer(reply.content)
                                                                             : std::nullopt;
      if (!category) {
        why = "invalid parse answer";
        detail = reply.kind == LlmSession::Reply::Kind::kAnswer ? "no {\"category\": ...} in '" + reply.content.substr(0, 120) + "'" : reply.detail;
        if (reply.kind == LlmSession::Reply::Kind::kAnswer) session_->count_invalid_answer(why, detail);
        continue;
      }
      if (*category == kNoCategory) {
        why = "LLM found no object";
        detail = "instruction '" + std::string(instruction) + "'";
        break;  // a valid answer: asking again would not change it
      }
      if (auto canonical = canonicalise(*category, known)) return Goal{*canonical, std::string(instruction)};
      why = "unknown category";
      detail = "'" + *category + "' is not a known category";
      session_->count_invalid_answer(why, detail);
    }
    session_->count_fallback(1, why, detail);
    return fallback_->parse(instruction);
  }

  std::vector<std::string> known_categories() const override { return fallback_->known_categories(); }

 private:
  // The LLM's category as the fallback spells it, or nullopt when the fallback does not know it.
  std::optional<std::string> canonicalise(const std::string& category, const std::vector<std::string>& known) const {
    if (!known.empty()) {
      const bool listed = std::find(known.begin(), known.end(), category) != known.end();
      return listed ? std::optional<std::string>(category) : std::nullopt;
    }
    try {
      return fallback_->parse(category).category;  // e.g. "couch" -> "sofa"
    } catch (const Error&) {
      return std::nullopt;
    }
  }

  std::shared_ptr<LlmSession> session_;
  std::shared_ptr<InstructionParser> fallback_;
};

class OpenAiScorer final : public RelevanceScorer {
 public:
  OpenAiScorer(std::shared_ptr<LlmSession> session, std::shared_ptr<RelevanceScorer> fallback)
      : session_(std::move(session)), fallback_(std::move(fallback)) {}

  // The fallback is consulted first for every label: it decides which labels are meaningless
  // (never sent to the LLM) and provides the answer for labels the LLM fails on.
  std::vector<Relevance> score(std::string_view target, const std::vector<std::string>& labels) override {
    std::vector<Relevance> fallback = fallback_->score(target, labels);
    if (fallback.size() != labels.size()) throw Error("openai backend: fallback scorer returned the wrong number of results");
    std::vector<Relevance> out(labels.size());
    std::map<std::string, std::vector<std::size_t>> pending;  // normalized label -> positions
    std::vector<std::string> order;                            // first spelling of each pending label
    const std::string target_key = normalize_label(target);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      out[i].label = labels[i];
      const std::string key = normalize_label(labels[i]);
      if (!fallback[i].score) {
        out[i] = fallback[i];  // meaningless: no score
      } else if (key == target_key) {
        out[i].score = 1.0;
        out[i].reason = "the target itself";
      } else {
        auto& slots = pending[key];
        if (slots.empty()) order.push_back(labels[i]);
        slots.push_back(i);
      }
    }
    const std::size_t batch = session_->options().max_labels_per_request;
    const LlmSession::Deadline deadline = session_->request_deadline();  // every chunk shares one deadline
    for (std::size_t begin = 0; begin < order.size(); begin += batch) {
      const std::vector<std::string> chunk(order.begin() + static_cast<std::ptrdiff_t>(begin),
                                           order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), begin + batch)));
      score_chunk(target, chunk, pending, fallback, out, deadline);
    }
    return out;
  }

 private:
  void score_chunk(std::string_view target, std::vector<std::string> chunk,
                   const std::map<std::string, std::vector<std::size_t>>& pending, const std::vector<Relevance>& fallback,
                   std::vector<Relevance>& out, LlmSession::Deadline deadline) {
    std::string why = "no answer";
    std::string detail;
    for (int attempt = 0; attempt < kAnswerAttempts && !chunk.empty(); ++attempt) {
      const LlmSession::Reply reply = session_->ask(render_relevance_prompt(target, chunk), deadline);
      if (reply.kind == LlmSession::Reply::Kind::kUnavailable) {
        why = reply.failure;
        detail = reply.detail;
        break;
      }
      std::vector<std::optional<LabelScore>> scores(chunk.size());
      if (reply.kind == LlmSession::Reply::Kind::kAnswer) scores = read_scores_answer(reply.content, chunk);
      std::vector<std::string> missing;
      for (std::size_t k = 0; k < chunk.size(); ++k) {
        if (!scores[k]) {
          missing.push_back(chunk[k]);
          continue;
        }
        for (const std::size_t i : pending.at(normalize_label(chunk[k]))) {
          out[i].score = scores[k]->score;
          out[i].reason = "llm: " + scores[k]->reason.substr(0, kMaxReasonChars);
        }
      }
      if (!missing.empty()) {
        why = "invalid relevance answer";
        detail = reply.kind == LlmSession::Reply::Kind::kAnswer
                     ? std::to_string(missing.size()) + " of " + std::to_string(chunk.size()) +
                           " labels without a valid score in '" + reply.content.substr(0, 120) + "'"
                     : reply.detail;
        if (reply.kind == LlmSession::Reply::Kind::kAnswer) session_->count_invalid_answer(why, detail);
      }
      chunk = std::move(missing);
    }
    std::int64_t fallbacks = 0;
    for (const std::string& label : chunk) {
      for (const std::size_t i : pending.at(normalize_label(label))) {
        out[i] = fallback[i];
        out[i].reason = std::string(kFallbackReasonPrefix) + fallback[i].reason;
        ++fallbacks;
      }
    }
    if (fallbacks > 0) session_->count_fallback(fallbacks, why, detail);
  }

  std::shared_ptr<LlmSession> session_;
  std::shared_ptr<RelevanceScorer> fallback_;
};

}  // namespace

OpenAiBackend make_openai_backend(const ReasoningOptions& options, std::shared_ptr<InstructionParser> fallback_parser,
                                  std::shared_ptr<RelevanceScorer> fallback_scorer) {
  if (!fallback_parser || !fallback_scorer) throw Error("openai backend: fallback parser and scorer are required");
  auto session = std::make_shared<LlmSession>(options);
  OpenAiBackend b;
  b.parser = std::make_shared<OpenAiParser>(session, std::move(fallback_parser));
  b.scorer = std::make_shared<OpenAiScorer>(session, std::move(fallback_scorer));
  b.stats = [session] { return session->stats(); };
  b.cancel = [session] { session->cancel(); };
  return b;
}

}  // namespace ssr::reasoning
