// SPDX-License-Identifier: Apache-2.0
// make_reasoner(): backend by name, each wrapped in the same caches (docs/reasoning.md).
#include <cstdint>
#include <cstdio>

#include "ssr/core/error.hpp"
#include "ssr/reasoning/caching_reasoner.hpp"
#include "ssr/reasoning/embedded_data.hpp"
#include "ssr/reasoning/kb_parser.hpp"
#include "ssr/reasoning/kb_scorer.hpp"
#include "ssr/reasoning/knowledge_base.hpp"
#include "ssr/reasoning/openai_backend.hpp"
#include "ssr/reasoning/reasoner.hpp"
#include "ssr/reasoning/reasoning_options.hpp"

namespace ssr::reasoning {
namespace {

// Content hash of the embedded prompt templates: the openai cache version.
std::string prompts_version() {
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto name : embedded_reasoning_data_names()) {
    if (name.substr(0, 8) != "prompts/") continue;
    for (const std::string_view part : {name, *embedded_reasoning_data(name)}) {
      for (unsigned char c : part) {
        h ^= c;
        h *= 1099511628211ULL;
      }
    }
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::shared_ptr<Reasoner> make_reasoner(const ReasoningOptions& options) {
  if (options.backend != "kb" && options.backend != "openai")
    throw Error("unknown reasoning backend \"" + options.backend + "\"; backends: kb, openai");
  std::string error;
  if (!reasoning_options_valid(options, &error)) throw Error("reasoning options: " + error);
  const std::shared_ptr<const KnowledgeBase> kb =
      options.knowledge_dir.empty() ? KnowledgeBase::embedded()
                                    : std::make_shared<const KnowledgeBase>(KnowledgeBase::load_directory(options.knowledge_dir));
  auto parser = std::make_shared<KbInstructionParser>(kb);
  auto scorer = std::make_shared<KbRelevanceScorer>(kb);
  ReasoningBackend backend;
  if (options.backend == "kb") {
    backend = ReasoningBackend{"kb", "kb", kb->version(), parser, scorer, {}};
  } else {
    OpenAiBackend llm = make_openai_backend(options, parser, scorer);
    // The fallback's knowledge is part of the version: a fallback answer may be cached too.
    backend = ReasoningBackend{"openai", options.llm_model, prompts_version() + "-" + kb->version(),
                               std::move(llm.parser), std::move(llm.scorer), std::move(llm.stats), scorer,
                               std::move(llm.cancel)};
  }
  return std::make_shared<CachingReasoner>(std::move(backend), kb, options);
}

}  // namespace ssr::reasoning
