// SPDX-License-Identifier: Apache-2.0
#include "ssr/reasoning/caching_reasoner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <string>
#include <thread>

#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/reasoning/kb_parser.hpp"
#include "ssr/reasoning/kb_scorer.hpp"
#include "ssr/reasoning/openai_backend.hpp"
#include "support/test_support.hpp"

namespace ssr::reasoning {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

// Counts what reaches the backend.
struct CountingParser : InstructionParser {
  explicit CountingParser(std::shared_ptr<InstructionParser> inner) : inner(std::move(inner)) {}
  Goal parse(std::string_view s) override {
    ++calls;
    return inner->parse(s);
  }
  std::shared_ptr<InstructionParser> inner;
  std::atomic<int> calls{0};
};

struct CountingScorer : RelevanceScorer {
  explicit CountingScorer(std::shared_ptr<RelevanceScorer> inner) : inner(std::move(inner)) {}
  std::vector<Relevance> score(std::string_view t, const std::vector<std::string>& labels) override {
    ++calls;
    labels_sent += static_cast<int>(labels.size());
    return inner->score(t, labels);
  }
  std::shared_ptr<RelevanceScorer> inner;
  std::atomic<int> calls{0};
  std::atomic<int> labels_sent{0};
};

struct ReasonerTest : ::testing::Test {
  std::shared_ptr<const KnowledgeBase> kb = KnowledgeBase::embedded();
  std::shared_ptr<CountingParser> parser =
      std::make_shared<CountingParser>(std::make_shared<KbInstructionParser>(kb));
  std::shared_ptr<CountingScorer> scorer = std::make_shared<CountingScorer>(std::make_shared<KbRelevanceScorer>(kb));
  std::shared_ptr<FakeClock> clock = std::make_shared<FakeClock>();
  std::filesystem::path file =
      test_support::scratch_dir("reasoner_test") /
      (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".jsonl");
  void TearDown() override { std::filesystem::remove(file); }

  ReasoningBackend backend(const std::string& version = "v1") {
    ReasoningBackend b{"kb", "kb", version, parser, scorer, {}};
    return b;
  }
  std::unique_ptr<CachingReasoner> make(ReasoningOptions o = {}, const std::string& version = "v1") {
    return std::make_unique<CachingReasoner>(backend(version), kb, o, clock);
  }
};

TEST_F(ReasonerTest, SecondParseIsACacheHitEvenWhenPhrasedDifferently) {
  auto r = make();
  EXPECT_EQ(r->parse("Someone might need a chair").category, "chair");
  const Goal g = r->parse("someone might need A CHAIR!");
  EXPECT_EQ(g.category, "chair");
  EXPECT_EQ(g.raw_instruction, "someone might need A CHAIR!");
  EXPECT_EQ(parser->calls, 1);
  const auto s = r->stats();
  EXPECT_EQ(s.parse_calls, 2);
  EXPECT_EQ(s.cache_hits, 1);
  EXPECT_EQ(s.cache_misses, 1);
}

TEST_F(ReasonerTest, ParseErrorsAreNotCached) {
  auto r = make();
  EXPECT_THROW(r->parse("bring me joy"), Error);
  EXPECT_THROW(r->parse("bring me joy"), Error);
  EXPECT_EQ(parser->calls, 2);
}

TEST_F(ReasonerTest, RelevanceBatchesOnlyUncachedLabelsAndFiltersMeaningless) {
  auto r = make();
  const auto first = r->relevance("bed", {"pillow", "wall", "sink", "pillow", "floor"});
  ASSERT_EQ(first.size(), 5u);
  EXPECT_EQ(first[0].label, "pillow");
  EXPECT_FALSE(first[1].score.has_value());
  EXPECT_EQ(first[1].reason, "meaningless label");
  ASSERT_TRUE(first[3].score.has_value());
  EXPECT_EQ(*first[3].score, *first[0].score);
  EXPECT_EQ(scorer->calls, 1);
  EXPECT_EQ(scorer->labels_sent, 2);  // pillow and sink once each; wall/floor never reach the backend

  const auto second = r->relevance("bed", {"Pillows", "sink", "nightstand"});
  EXPECT_EQ(scorer->calls, 2);
  EXPECT_EQ(scorer->labels_sent, 4);  // "Pillows" (a new spelling is a new key) and nightstand
  EXPECT_EQ(second[1].score, first[2].score);
  EXPECT_EQ(second[1].reason, first[2].reason);

  const auto s = r->stats();
  EXPECT_EQ(s.relevance_queries, 8);
  EXPECT_EQ(s.meaningless_filtered, 2);
  EXPECT_EQ(s.cache_misses, 4);  // pillow, sink, pillows, nightstand
  EXPECT_EQ(s.cache_hits, 2);    // the duplicate pillow, the second sink
  EXPECT_TRUE(r->is_meaningless("Ceiling"));
  EXPECT_FALSE(r->is_meaningless("bed"));
}

TEST_F(ReasonerTest, TargetSpellingsShareCacheEntriesButTargetsDoNot) {
  auto r = make();
  r->relevance("tv_monitor", {"sofa"});
  r->relevance("TV monitor", {"sofa"});
  EXPECT_EQ(scorer->calls, 1);
  r->relevance("bed", {"sofa"});
  EXPECT_EQ(scorer->calls, 2);
}

TEST_F(ReasonerTest, EntriesExpireAfterTheTtl) {
  ReasoningOptions o;
  o.cache_ttl_hours = 1;
  auto r = make(o);
  r->relevance("bed", {"pillow"});
  clock->advance(59min);
  r->relevance("bed", {"pillow"});
  EXPECT_EQ(scorer->calls, 1);
  clock->advance(1min);
  r->relevance("bed", {"pillow"});
  EXPECT_EQ(scorer->calls, 2);
}

TEST_F(ReasonerTest, PersistentCacheServesARestartWithoutBackendCalls) {
  ReasoningOptions o;
  o.cache_file = file.string();
  {
    auto r = make(o);
    r->parse("find the couch");
    r->relevance("sofa", {"tv", "bathtub", "wall"});
  }
  EXPECT_EQ(parser->calls, 1);
  EXPECT_EQ(scorer->calls, 1);
  auto again = make(o);
  EXPECT_EQ(again->loaded_from_file(), 3u);
  EXPECT_EQ(again->parse("Find the couch.").category, "sofa");
  const auto rel = again->relevance("sofa", {"tv", "bathtub", "wall"});
  EXPECT_EQ(parser->calls, 1);
  EXPECT_EQ(scorer->calls, 1);
  EXPECT_GT(*rel[0].score, *rel[1].score);
  // A different knowledge version ignores the old entries.
  auto other = make(o, "v2");
  EXPECT_EQ(other->loaded_from_file(), 0u);
  // After the TTL the file serves nothing.
  clock->advance(25h);
  EXPECT_EQ(make(o)->loaded_from_file(), 0u);
}

TEST_F(ReasonerTest, PersistentCacheSurvivesATornFile) {
  ReasoningOptions o;
  o.cache_file = file.string();
  make(o)->relevance("bed", {"pillow"});
  append_line(file, "garbage");
  {
    std::ofstream out(file, std::ios::app);
    out << "{\"key\": \"kb|kb|v1|rel|bed|sink\", \"time_ms\": ";  // torn by a crash
  }
  auto r = make(o);
  EXPECT_EQ(r->loaded_from_file(), 1u);
  EXPECT_EQ(r->garbage_in_file(), 2u);
  r->relevance("bed", {"pillow", "sink"});
  EXPECT_EQ(scorer->labels_sent, 2);  // pillow from the file, sink asked again
  EXPECT_EQ(make(o)->loaded_from_file(), 2u);
}

// Stands in for the openai backend while its server is down.
struct FallbackScorer : RelevanceScorer {
  std::vector<Relevance> score(std::string_view, const std::vector<std::string>& labels) override {
    ++calls;
    std::vector<Relevance> out;
    for (const auto& l : labels) out.push_back({l, 0.5, std::string(kFallbackReasonPrefix) + "level 2: ..."});
    return out;
  }
  int calls = 0;
};

TEST_F(ReasonerTest, FallbackAnswersAreCachedInMemoryButNotPersisted) {
  ReasoningOptions o;
  o.cache_file = file.string();
  auto fallback = std::make_shared<FallbackScorer>();
  ReasoningBackend b{"openai", "m", "p1", parser, fallback, {}};
  {
    CachingReasoner r(b, kb, o, clock);
    r.relevance("bed", {"pillow"});
    r.relevance("bed", {"pillow"});
    EXPECT_EQ(fallback->calls, 1);
  }
  CachingReasoner again(b, kb, o, clock);
  EXPECT_EQ(again.loaded_from_file(), 0u);
}

TEST_F(ReasonerTest, ConcurrentEpisodesShareOneReasoner) {
  auto r = make();
  std::vector<std::thread> threads;
  std::atomic<int> wrong{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        const auto rel = r->relevance("bed", {"pillow", "sink", "wall", "nightstand"});
        if (!rel[0].score || !rel[3].score || rel[2].score || *rel[0].score <= *rel[1].score) ++wrong;
        if (r->parse("find a place to sleep").category != "bed") ++wrong;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(wrong, 0);
  const auto s = r->stats();
  EXPECT_EQ(s.relevance_queries, 4 * 200 * 4);
  EXPECT_EQ(s.meaningless_filtered, 4 * 200);
  EXPECT_EQ(s.cache_hits + s.cache_misses, 4 * 200 * 3 + 4 * 200);
}

TEST_F(ReasonerTest, BackendStatsAreMerged) {
  ReasoningBackend b = backend();
  b.stats = [] {
    ReasoningStats s;
    s.llm_requests = 3;
    s.fallbacks = 1;
    s.prompt_tokens = 100;
    return s;
  };
  CachingReasoner r(b, kb, {}, clock);
  r.parse("find a bed");
  const auto s = r.stats();
  EXPECT_EQ(s.llm_requests, 3);
  EXPECT_EQ(s.fallbacks, 1);
  EXPECT_EQ(s.prompt_tokens, 100);
  EXPECT_EQ(s.parse_calls, 1);
}

TEST(MakeReasoner, KbIsTheDefaultAndUnknownBackendsAreListed) {
  const auto r = make_reasoner(ReasoningOptions{});
  EXPECT_EQ(r->parse("Help me find the fire_extinguisher").category, "fire_extinguisher");
  const auto rel = r->relevance("bed", {"pillow", "sink", "nightstand", "wall"});
  EXPECT_GT(*rel[0].score, *rel[1].score);
  EXPECT_FALSE(rel[3].score.has_value());
  EXPECT_GE(r->known_categories().size(), 80u);
  ReasoningOptions bad;
  bad.backend = "gpt";
  try {
    make_reasoner(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown reasoning backend \"gpt\"; backends: kb, openai"));
  }
  ReasoningOptions zero;
  zero.cache_capacity = 0;
  EXPECT_THROW(make_reasoner(zero), Error);
  ReasoningOptions dir;
  dir.knowledge_dir = "/nonexistent/knowledge";
  EXPECT_THROW(make_reasoner(dir), Error);
}

}  // namespace
}  // namespace ssr::reasoning
