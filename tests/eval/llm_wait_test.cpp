// SPDX-License-Identifier: Apache-2.0
// The planning cycle and a slow LLM, end to end through run_episode: in async mode an LLM that has
// not answered changes nothing (the kb's scores stand, the same trajectory as the kb backend) and no
// cycle waits; in sync mode the cycles wait and the wait is reported apart from planning time.
// The LLM is an in-process scorer behind the real CachingReasoner (no network, no timing).
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "eval/two_rooms_episode.hpp"
#include "ssr/eval/result.hpp"
#include "ssr/eval/runner.hpp"
#include "ssr/eval/summary.hpp"
#include "ssr/reasoning/caching_reasoner.hpp"
#include "ssr/reasoning/kb_parser.hpp"
#include "ssr/reasoning/kb_scorer.hpp"
#include "ssr/reasoning/knowledge_base.hpp"
#include "ssr/sim/scene.hpp"

namespace ssr::eval {
namespace {

using reasoning::Relevance;

// An LLM that answers only once open() is called; every call blocks until then.
class GatedLlm final : public reasoning::RelevanceScorer {
 public:
  std::vector<Relevance> score(std::string_view, const std::vector<std::string>& labels) override {
    std::unique_lock lock(mutex_);
    ++calls_;
    opened_.wait(lock, [this] { return open_; });
    std::vector<Relevance> out;
    for (const auto& l : labels) out.push_back({l, 0.9, "llm: gated", false});
    return out;
  }
  void open() {
    {
      std::lock_guard lock(mutex_);
      open_ = true;
    }
    opened_.notify_all();
  }
  int calls() {
    std::lock_guard lock(mutex_);
    return calls_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable opened_;
  bool open_ = false;
  int calls_ = 0;
};

// An LLM that takes a few milliseconds per request and then answers like the kb would.
class SlowLlm final : public reasoning::RelevanceScorer {
 public:
  explicit SlowLlm(std::shared_ptr<reasoning::RelevanceScorer> kb) : kb_(std::move(kb)) {}
  std::vector<Relevance> score(std::string_view target, const std::vector<std::string>& labels) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    return kb_->score(target, labels);
  }

 private:
  std::shared_ptr<reasoning::RelevanceScorer> kb_;
};

std::shared_ptr<reasoning::CachingReasoner> llm_reasoner(std::shared_ptr<reasoning::RelevanceScorer> llm,
                                                         const std::string& mode) {
  const auto kb = reasoning::KnowledgeBase::embedded();
  reasoning::ReasoningOptions options;
  options.llm_mode = mode;
  reasoning::ReasoningBackend backend{"fake-llm", "m", "v", std::make_shared<reasoning::KbInstructionParser>(kb),
                                      std::move(llm), {}, std::make_shared<reasoning::KbRelevanceScorer>(kb), {}};
  return std::make_shared<reasoning::CachingReasoner>(std::move(backend), kb, options);
}

struct Fixture {
  const SceneTruth& truth = test_episodes::two_rooms();
  Episode episode = test_episodes::kitchen_to_sofa("I want to find a couch");
  RunOptions options;
  Fixture() { options.max_steps = 60; }
  EpisodeRun run(const std::shared_ptr<reasoning::Reasoner>& reasoner) const {
    return run_episode(truth, episode, PlannerSpec{"ssr", YAML::Node(), reasoner, "ssr"}, options);
  }
};

TEST(LlmWait, AnLlmThatHasNotAnsweredLeavesTheEpisodeAsWithTheKnowledgeBase) {
  const Fixture f;
  const EpisodeRun kb = f.run(reasoning::make_reasoner());
  auto llm = std::make_shared<GatedLlm>();
  auto reasoner = llm_reasoner(llm, "async");
  ASSERT_TRUE(reasoner->answers_asynchronously());
  const EpisodeRun async = f.run(reasoner);
  // Every label stayed pending, so every score was the kb's: the same episode, bit for bit.
  ASSERT_EQ(async.positions.size(), kb.positions.size());
  for (std::size_t i = 0; i < kb.positions.size(); ++i) EXPECT_EQ(async.positions[i], kb.positions[i]) << i;
  EXPECT_EQ(async.result.stop_reason, kb.result.stop_reason);
  EXPECT_GT(async.result.counters.at("llm_provisional_labels"), 0);
  EXPECT_EQ(async.result.counters.at("llm_answers_used"), 0);
  EXPECT_EQ(kb.result.counters.count("llm_provisional_labels"), 0u);  // kb results keep their keys
  // No cycle waited on the LLM, although its first request is still blocked right now.
  EXPECT_EQ(async.result.metrics.llm_wait_ms.max, 0.0);
  EXPECT_GE(reasoner->requests_in_flight(), 1u);
  EXPECT_GE(reasoner->stats().async_requests, 1);
  llm->open();  // lets the worker finish, so the reasoner's destructor joins it
  reasoner.reset();
  EXPECT_GE(llm->calls(), 1);
}

TEST(LlmWait, SyncModeWaitsAndReportsTheWaitApartFromPlanningTime) {
  const Fixture f;
  const auto kb = std::make_shared<reasoning::KbRelevanceScorer>(reasoning::KnowledgeBase::embedded());
  auto reasoner = llm_reasoner(std::make_shared<SlowLlm>(kb), "sync");
  EXPECT_FALSE(reasoner->answers_asynchronously());
  const EpisodeRun sync = f.run(reasoner);
  const auto& m = sync.result.metrics;
  EXPECT_GT(m.llm_wait_ms.max, 0.0);
  EXPECT_LE(m.llm_wait_ms.max, m.planning_ms.max);  // the wait is part of the cycle it happened in
  EXPECT_EQ(sync.result.counters.count("llm_provisional_labels"), 0u);
  // The SlowLlm answers what the kb would, so the episode is the kb's one.
  const EpisodeRun plain = f.run(reasoning::make_reasoner());
  EXPECT_EQ(plain.result.metrics.llm_wait_ms.max, 0.0);
  ASSERT_EQ(sync.positions.size(), plain.positions.size());
  for (std::size_t i = 0; i < plain.positions.size(); ++i) EXPECT_EQ(sync.positions[i], plain.positions[i]) << i;
}

TEST(LlmWait, ResultLinesCarryTheWaitAndOldLinesReadAsNoWait) {
  EpisodeResult r;
  r.planner = "ssr";
  r.episode_id = "e";
  r.metrics.llm_wait_ms = {1.5, 2.5, 3.5};
  r.metrics.planning_ms = {4.0, 5.0, 6.0};
  const EpisodeResult back = result_from_json_line(result_to_json_line(r), "test");
  EXPECT_DOUBLE_EQ(back.metrics.llm_wait_ms.p95, 2.5);
  EXPECT_DOUBLE_EQ(back.metrics.llm_wait_ms.max, 3.5);
  auto j = nlohmann::json::parse(result_to_json_line(r));
  j.erase("llm_wait_ms");
  EXPECT_EQ(result_from_json_line(j.dump(), "old").metrics.llm_wait_ms.max, 0.0);
  j["llm_wait_ms"] = {{"mean", -1.0}, {"p95", 0.0}, {"max", 0.0}};
  EXPECT_THROW(result_from_json_line(j.dump(), "bad"), Error);
}

TEST(LlmWait, SummaryTableShowsTheWaitColumnOnlyWhenACycleWaited) {
  EpisodeResult r;
  r.planner = "ssr";
  r.episode_id = "e";
  r.metrics.steps = 1;
  std::vector<EpisodeResult> results{r};
  EXPECT_EQ(summary_to_markdown(summarize(results)).find("LLM wait"), std::string::npos);  // kb: as before
  results[0].metrics.llm_wait_ms = {1.0, 2.0, 3.0};
  const auto s = summarize(results);
  EXPECT_DOUBLE_EQ(s[0].llm_wait_ms_p95, 2.0);
  EXPECT_DOUBLE_EQ(s[0].llm_wait_ms_max, 3.0);
  const std::string md = summary_to_markdown(s);
  EXPECT_NE(md.find("| Plan ms (p95) | LLM wait ms (p95) |"), std::string::npos) << md;
  EXPECT_NE(md.find(" | 2.00 |\n"), std::string::npos) << md;
}

}  // namespace
}  // namespace ssr::eval
