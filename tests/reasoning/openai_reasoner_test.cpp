// SPDX-License-Identifier: Apache-2.0
// make_reasoner({backend: openai}) end to end: the LLM answers through the caches, the real kb
// is the fallback when the server is gone, and the kb's categories are offered to the LLM.
#include <gtest/gtest.h>

#include "reasoning/llm_test_server.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::reasoning {
namespace {

using nlohmann::json;
using testing::CannedResponse;
using testing::completion;
using testing::LocalLlmServer;

ReasoningOptions openai_options(const std::string& url) { return testing::local_llm_options(url, 0.3, 0.5, 0); }

TEST(OpenAiReasoner, LlmScoresGoThroughTheCacheAndMeaninglessLabelsNeverReachTheServer) {
  LocalLlmServer server([](const json&, int) {
    return CannedResponse{200, completion(R"({"scores":[{"label":"pillow","score":0.95,"reason":"on the bed"}]})"), 0};
  });
  auto r = make_reasoner(openai_options(server.base_url()));
  const auto first = r->relevance("bed", {"pillow", "wall"});
  ASSERT_EQ(first.size(), 2u);
  EXPECT_DOUBLE_EQ(*first[0].score, 0.95);
  EXPECT_FALSE(first[1].score.has_value());
  const auto second = r->relevance("bed", {"pillow"});
  EXPECT_DOUBLE_EQ(*second[0].score, 0.95);
  EXPECT_EQ(server.requests().size(), 1u);  // the second query was a cache hit
  for (const auto& req : server.requests()) {
    EXPECT_EQ(req.body["messages"][1]["content"].get<std::string>().find("wall"), std::string::npos);
  }
  EXPECT_EQ(r->stats().llm_requests, 1);
  EXPECT_GE(r->stats().cache_hits, 1);
}

TEST(OpenAiReasoner, ParsingOffersTheKnowledgeBaseCategories) {
  LocalLlmServer server([](const json&, int) { return CannedResponse{200, completion(R"({"category":"toilet"})"), 0}; });
  auto r = make_reasoner(openai_options(server.base_url()));
  EXPECT_EQ(r->parse("where's the loo?").category, "toilet");
  ASSERT_EQ(server.requests().size(), 1u);
  const std::string user = server.requests()[0].body["messages"][1]["content"].get<std::string>();
  EXPECT_NE(user.find("Allowed categories: "), std::string::npos);
  EXPECT_NE(user.find("fire_extinguisher"), std::string::npos);
}

TEST(OpenAiReasoner, DeadServerFallsBackToTheKnowledgeBase) {
  auto kb = make_reasoner({});
  auto r = make_reasoner(openai_options("http://127.0.0.1:" + std::to_string(testing::closed_port()) + "/v1"));
  const std::vector<std::string> labels = {"pillow", "sink", "nightstand"};
  const auto expected = kb->relevance("bed", labels);
  const auto got = r->relevance("bed", labels);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_DOUBLE_EQ(*got[i].score, *expected[i].score) << labels[i];
  EXPECT_EQ(r->parse("Someone might need a chair").category, "chair");
  EXPECT_EQ(r->stats().fallbacks, 4);  // three labels and one instruction
  EXPECT_GE(r->stats().llm_failures, 1);
}

}  // namespace
}  // namespace ssr::reasoning
