// SPDX-License-Identifier: Apache-2.0
// The openai backend against a local OpenAI-compatible server: request format, good and fenced
// answers, garbage, HTTP errors, timeouts, a closed port, batching and the circuit breaker.
#include "ssr/reasoning/openai_backend.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <sstream>

#include "reasoning/llm_test_server.hpp"
#include "ssr/core/error.hpp"

namespace ssr::reasoning {
namespace {

using testing::CannedResponse;
using testing::completion;
using testing::FakeParser;
using testing::FakeScorer;
using testing::LocalLlmServer;
using nlohmann::json;

// Routes spdlog's default logger into a string for the test's lifetime.
class WarningCapture {
 public:
  WarningCapture() : previous_(spdlog::default_logger()) {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out_);
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));
  }
  ~WarningCapture() { spdlog::set_default_logger(previous_); }
  /// Warning lines about failure kind `kind` (each line names its kind as "): <kind>: ").
  int count(const std::string& kind) const {
    std::istringstream in(out_.str());
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.find("[warning]") != std::string::npos && line.find("): " + kind + ": ") != std::string::npos) ++n;
    }
    return n;
  }

 private:
  std::ostringstream out_;
  std::shared_ptr<spdlog::logger> previous_;
};

ReasoningOptions fast_options(const std::string& url) { return testing::local_llm_options(url, 0.3, 0.5, 1); }

OpenAiBackend make(const ReasoningOptions& o, std::vector<std::string> known = {}) {
  return make_openai_backend(o, std::make_shared<FakeParser>(std::move(known)), std::make_shared<FakeScorer>());
}

std::string user_text(const json& body) { return body["messages"][1]["content"].get<std::string>(); }

LocalLlmServer::Handler always(int status, const std::string& body) {
  return [=](const json&, int) { return CannedResponse{status, body, 0}; };
}

TEST(OpenAiBackend, RequestCarriesModelMessagesTemperatureAndKey) {
  setenv("SSR_TEST_LLM_KEY", "sekret", 1);
  LocalLlmServer server(always(200, completion(R"({"scores":[{"label":"pillow","score":0.9,"reason":"r"}]})")));
  ReasoningOptions o = fast_options(server.base_url());
  o.temperature = 0.15;
  o.api_key_env = "SSR_TEST_LLM_KEY";
  make(o).scorer->score("bed", {"pillow"});
  const auto requests = server.requests();
  ASSERT_EQ(requests.size(), 1u);
  const json& body = requests[0].body;
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_DOUBLE_EQ(body["temperature"].get<double>(), 0.15);
  ASSERT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][0]["role"], "system");
  EXPECT_EQ(body["messages"][1]["role"], "user");
  EXPECT_NE(body["messages"][0]["content"].get<std::string>().find("Scene localization"), std::string::npos);
  EXPECT_NE(user_text(body).find("Target object: bed"), std::string::npos);
  EXPECT_NE(user_text(body).find("\"pillow\""), std::string::npos);
  EXPECT_EQ(body["response_format"]["type"], "json_object");
  EXPECT_EQ(requests[0].authorization, "Bearer sekret");
  unsetenv("SSR_TEST_LLM_KEY");
}

TEST(OpenAiBackend, NoKeyMeansNoAuthorizationHeader) {
  LocalLlmServer server(always(200, completion(R"({"category":"chair"})")));
  make(fast_options(server.base_url())).parser->parse("a chair please");
  ASSERT_EQ(server.requests().size(), 1u);
  EXPECT_EQ(server.requests()[0].authorization, "");
}

TEST(OpenAiBackend, GoodAnswerGivesTheLlmScoresAndCountsTokens) {
  LocalLlmServer server(always(200, completion(R"({"scores":[{"label":"pillow","score":0.9,"reason":"on the bed"},
      {"label":"sink","score":0.1,"reason":"bathroom"}]})", 120, 30)));
  auto b = make(fast_options(server.base_url()));
  const auto r = b.scorer->score("bed", {"pillow", "sink"});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].label, "pillow");
  EXPECT_DOUBLE_EQ(*r[0].score, 0.9);
  EXPECT_EQ(r[0].reason, "llm: on the bed");
  EXPECT_DOUBLE_EQ(*r[1].score, 0.1);
  const ReasoningStats s = b.stats();
  EXPECT_EQ(s.llm_requests, 1);
  EXPECT_EQ(s.llm_failures, 0);
  EXPECT_EQ(s.fallbacks, 0);
  EXPECT_EQ(s.prompt_tokens, 120);
  EXPECT_EQ(s.completion_tokens, 30);
  EXPECT_GT(s.llm_latency_ms, 0.0);
}

TEST(OpenAiBackend, FencedJsonWithProseIsAccepted) {
  LocalLlmServer server(always(200, completion("Sure! Here you go:\n```json\n{\"scores\": [{\"label\": \"pillow\", "
                                               "\"score\": 0.85, \"reason\": \"bedroom\"},]}\n```\nHope this helps.")));
  auto b = make(fast_options(server.base_url()));
  const auto r = b.scorer->score("bed", {"pillow"});
  EXPECT_DOUBLE_EQ(*r[0].score, 0.85);
  EXPECT_EQ(b.stats().fallbacks, 0);
}

TEST(OpenAiBackend, GarbageIsRetriedOnceThenFallsBackWithOneWarning) {
  WarningCapture warnings;
  LocalLlmServer server(always(200, completion("I am just a language model and cannot rate objects.")));
  auto b = make(fast_options(server.base_url()));
  const auto r = b.scorer->score("bed", {"pillow", "sink"});
  EXPECT_DOUBLE_EQ(*r[0].score, FakeScorer::kFallbackScore);
  EXPECT_EQ(r[0].reason, "fallback: fake");
  EXPECT_DOUBLE_EQ(*r[1].score, FakeScorer::kFallbackScore);
  b.scorer->score("bed", {"lamp"});  // same failure kind again: counted, not warned again
  const ReasoningStats s = b.stats();
  EXPECT_EQ(s.llm_requests, 4);   // two queries x (first answer + one retry)
  EXPECT_EQ(s.llm_failures, 4);
  EXPECT_EQ(s.fallbacks, 3);      // labels answered by the fallback
  EXPECT_EQ(warnings.count("invalid relevance answer"), 1);
}

TEST(OpenAiBackend, NonCompletionBodiesAreRetriedOnceThenFallBack) {
  for (const std::string& body : {std::string("<html>502 Bad Gateway</html>"), std::string(R"({"choices": []})"),
                                   std::string(R"({"choices": [{"message": {"content": null}}]})")}) {
    LocalLlmServer server(always(200, body));
    auto b = make(fast_options(server.base_url()));
    EXPECT_DOUBLE_EQ(*b.scorer->score("bed", {"pillow"})[0].score, FakeScorer::kFallbackScore) << body;
    EXPECT_EQ(server.requests().size(), 2u) << body;
    EXPECT_EQ(b.stats().llm_failures, 2) << body;
    EXPECT_EQ(b.stats().fallbacks, 1) << body;
  }
}

TEST(OpenAiBackend, OversizedResponseIsCutOffAndFallsBack) {
  LocalLlmServer server(always(200, completion(std::string(5u << 20, 'x'))));
  auto b = make(fast_options(server.base_url()));
  EXPECT_DOUBLE_EQ(*b.scorer->score("bed", {"pillow"})[0].score, FakeScorer::kFallbackScore);
  EXPECT_EQ(b.stats().fallbacks, 1);
}

TEST(OpenAiBackend, RetryAsksOnlyForTheLabelsStillMissing) {
  LocalLlmServer server([](const json&, int index) {
    if (index == 0) return CannedResponse{200, completion(R"({"scores":[{"label":"pillow","score":0.9}]})"), 0};
    return CannedResponse{200, completion(R"({"scores":[{"label":"nightstand","score":0.8,"reason":"beside it"}]})"), 0};
  });
  auto b = make(fast_options(server.base_url()));
  const auto r = b.scorer->score("bed", {"pillow", "nightstand"});
  EXPECT_DOUBLE_EQ(*r[0].score, 0.9);
  EXPECT_DOUBLE_EQ(*r[1].score, 0.8);
  const auto requests = server.requests();
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_EQ(user_text(requests[1].body).find("pillow"), std::string::npos);
  EXPECT_NE(user_text(requests[1].body).find("nightstand"), std::string::npos);
  EXPECT_EQ(b.stats().llm_failures, 1);
  EXPECT_EQ(b.stats().fallbacks, 0);
}

TEST(OpenAiBackend, OutOfRangeAndNonNumericScoresAreInvalid) {
  LocalLlmServer server(always(200, completion(R"({"scores":[{"label":"pillow","score":85},
      {"label":"sink","score":"high"},{"label":"lamp","score":0.5}]})")));
  auto b = make(fast_options(server.base_url()));
  const auto r = b.scorer->score("bed", {"pillow", "sink", "lamp"});
  EXPECT_DOUBLE_EQ(*r[0].score, FakeScorer::kFallbackScore);
  EXPECT_DOUBLE_EQ(*r[1].score, FakeScorer::kFallbackScore);
  EXPECT_DOUBLE_EQ(*r[2].score, 0.5);
  EXPECT_EQ(b.stats().fallbacks, 2);
  EXPECT_EQ(server.requests().size(), 2u);
}

TEST(OpenAiBackend, Http500IsRetriedThenFallsBack) {
  WarningCapture warnings;
  LocalLlmServer server(always(500, R"({"error":"boom"})"));
  ReasoningOptions o = fast_options(server.base_url());
  o.max_retries = 2;
  auto b = make(o);
  const auto r = b.scorer->score("bed", {"pillow"});
  EXPECT_DOUBLE_EQ(*r[0].score, FakeScorer::kFallbackScore);
  EXPECT_EQ(server.requests().size(), 3u);  // first + 2 retries
  EXPECT_EQ(b.stats().llm_requests, 3);
  EXPECT_EQ(b.stats().llm_failures, 3);
  EXPECT_EQ(b.stats().fallbacks, 1);
  EXPECT_EQ(warnings.count("server error"), 1);
}

TEST(OpenAiBackend, Http400IsNotRetried) {
  LocalLlmServer server(always(400, R"({"error":"unknown model"})"));
  ReasoningOptions o = fast_options(server.base_url());
  o.max_retries = 3;
  auto b = make(o);
  EXPECT_DOUBLE_EQ(*b.scorer->score("bed", {"pillow"})[0].score, FakeScorer::kFallbackScore);
  EXPECT_EQ(server.requests().size(), 1u);
  EXPECT_EQ(b.stats().fallbacks, 1);
}

TEST(OpenAiBackend, SlowServerTimesOutQuicklyAndFallsBack) {
  WarningCapture warnings;
  LocalLlmServer server([](const json&, int) { return CannedResponse{200, completion(R"({"category":"chair"})"), 5.0}; });
  ReasoningOptions o = fast_options(server.base_url());
  o.total_timeout_s = 0.3;
  o.max_retries = 3;
  auto b = make(o);
  const auto start = std::chrono::steady_clock::now();
  const Goal g = b.parser->parse("take me to the bed");
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(g.category, "bed");  // the fallback's answer, not the server's late "chair"
  EXPECT_LT(elapsed, 1.5);       // one 0.3 s deadline for the whole call, far below the server's 5 s
  // The first attempt used the whole deadline, so no retry was sent (before: 4 attempts x 0.3 s).
  EXPECT_EQ(b.stats().llm_requests, 1);
  EXPECT_EQ(b.stats().fallbacks, 1);
  EXPECT_EQ(warnings.count("timeout"), 1);
}

TEST(OpenAiBackend, ClosedPortFallsBackWithoutHanging) {
  WarningCapture warnings;
  auto b = make(fast_options("http://127.0.0.1:" + std::to_string(testing::closed_port()) + "/v1"));
  const auto start = std::chrono::steady_clock::now();
  const auto r = b.scorer->score("bed", {"pillow", "wall"});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_DOUBLE_EQ(*r[0].score, FakeScorer::kFallbackScore);
  EXPECT_FALSE(r[1].score.has_value());  // meaningless stays meaningless
  EXPECT_EQ(b.stats().fallbacks, 1);
  EXPECT_EQ(b.stats().llm_failures, 2);  // first attempt + one retry, both refused
  EXPECT_EQ(warnings.count("connection failed"), 1);
}

TEST(OpenAiBackend, BreakerSkipsTheServerAfterRepeatedTransportFailures) {
  ReasoningOptions o = fast_options("http://127.0.0.1:" + std::to_string(testing::closed_port()) + "/v1");
  o.max_retries = 0;
  o.breaker_failures = 2;
  o.breaker_cooldown_s = 60;
  auto b = make(o);
  for (int i = 0; i < 5; ++i) b.scorer->score("bed", {"pillow"});
  EXPECT_EQ(b.stats().llm_requests, 2);  // the breaker opened after two refused calls
  EXPECT_EQ(b.stats().fallbacks, 5);
}

TEST(OpenAiBackend, BreakerProbesAgainAfterTheCooldown) {
  LocalLlmServer server([](const json&, int index) {
    if (index < 2) return CannedResponse{503, "busy", 0};
    return CannedResponse{200, completion(R"({"scores":[{"label":"pillow","score":0.9}]})"), 0};
  });
  ReasoningOptions o = fast_options(server.base_url());
  o.max_retries = 0;
  o.breaker_failures = 2;
  o.breaker_cooldown_s = 0.05;
  auto b = make(o);
  b.scorer->score("bed", {"pillow"});
  b.scorer->score("bed", {"pillow"});
  EXPECT_DOUBLE_EQ(*b.scorer->score("bed", {"pillow"})[0].score, FakeScorer::kFallbackScore);  // open
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  EXPECT_DOUBLE_EQ(*b.scorer->score("bed", {"pillow"})[0].score, 0.9);
  EXPECT_EQ(server.requests().size(), 3u);
}

TEST(OpenAiBackend, LabelsAreBatchedAndMeaninglessOrTargetLabelsAreNotSent) {
  LocalLlmServer server([](const json& body, int) {
    const auto labels = body["messages"][1]["content"].get<std::string>();
    json scores = json::array();
    for (const char* l : {"a", "b", "c", "d", "e"}) {
      if (labels.find('"' + std::string(l) + '"') != std::string::npos) scores.push_back({{"label", l}, {"score", 0.5}});
    }
    return CannedResponse{200, completion(json{{"scores", scores}}.dump()), 0};
  });
  ReasoningOptions o = fast_options(server.base_url());
  o.max_labels_per_request = 2;
  auto b = make(o);
  const auto r = b.scorer->score("bed", {"a", "wall", "b", "bed", "c", "d", "a", "e"});
  ASSERT_EQ(r.size(), 8u);
  EXPECT_EQ(server.requests().size(), 3u);  // a,b | c,d | e (the repeated "a" is asked once)
  EXPECT_FALSE(r[1].score.has_value());
  EXPECT_DOUBLE_EQ(*r[3].score, 1.0);
  for (std::size_t i : {0u, 2u, 4u, 5u, 6u, 7u}) EXPECT_DOUBLE_EQ(*r[i].score, 0.5) << i;
  for (const auto& req : server.requests()) {
    EXPECT_EQ(user_text(req.body).find("\"wall\""), std::string::npos);
    EXPECT_EQ(user_text(req.body).find("\"bed\""), std::string::npos);
  }
}

TEST(OpenAiBackend, ParserAcceptsAKnownCategory) {
  LocalLlmServer server(always(200, completion("```json\n{\"category\": \"Chair\"}\n```")));
  auto b = make(fast_options(server.base_url()), {"bed", "chair", "toilet"});
  const Goal g = b.parser->parse("Someone might need somewhere to sit");
  EXPECT_EQ(g.category, "chair");
  EXPECT_EQ(g.raw_instruction, "Someone might need somewhere to sit");
  EXPECT_NE(user_text(server.requests()[0].body).find("Allowed categories: bed, chair, toilet"), std::string::npos);
  EXPECT_EQ(b.stats().fallbacks, 0);
}

TEST(OpenAiBackend, ParserCanonicalisesThroughTheFallbackWhenItListsNoCategories) {
  LocalLlmServer server(always(200, completion(R"({"category": "couch"})")));
  auto b = make(fast_options(server.base_url()));
  EXPECT_EQ(b.parser->parse("somewhere to lie down in the living room").category, "sofa");
  EXPECT_EQ(user_text(server.requests()[0].body).find("Allowed categories"), std::string::npos);
}

TEST(OpenAiBackend, UnknownCategoryIsRetriedThenFallsBack) {
  WarningCapture warnings;
  LocalLlmServer server(always(200, completion(R"({"category": "unicorn"})")));
  auto b = make(fast_options(server.base_url()), {"bed", "chair"});
  EXPECT_EQ(b.parser->parse("I need a chair").category, "chair");  // the fallback parsed the instruction
  EXPECT_EQ(server.requests().size(), 2u);
  EXPECT_EQ(b.stats().fallbacks, 1);
  EXPECT_EQ(b.stats().llm_failures, 2);
  EXPECT_EQ(warnings.count("unknown category"), 1);
}

TEST(OpenAiBackend, NoObjectAnswerLetsTheFallbackReportTheError) {
  LocalLlmServer server(always(200, completion(R"({"category": "none"})")));
  auto b = make(fast_options(server.base_url()));
  EXPECT_THROW(b.parser->parse("bring me joy"), Error);
  EXPECT_EQ(server.requests().size(), 1u);  // a valid "none" is not asked again
  EXPECT_EQ(b.stats().fallbacks, 1);
}

TEST(OpenAiBackend, InvalidOptionsAreRejected) {
  ReasoningOptions o = fast_options("http://127.0.0.1:1/v1");
  o.temperature = 3;
  EXPECT_THROW(make(o), Error);
  o = fast_options("ftp://x");
  EXPECT_THROW(make(o), Error);
  o = fast_options("http://127.0.0.1:1/v1");
  o.max_labels_per_request = 0;
  EXPECT_THROW(make(o), Error);
  o = fast_options("http://127.0.0.1:1/v1");
  o.total_timeout_s = 0;
  EXPECT_THROW(make(o), Error);
  EXPECT_THROW(make_openai_backend(fast_options("http://127.0.0.1:1/v1"), nullptr, std::make_shared<FakeScorer>()), Error);
}

TEST(OpenAiBackend, ConcurrentQueriesKeepConsistentCounts) {
  LocalLlmServer server(always(200, completion(R"({"scores":[{"label":"pillow","score":0.9}]})", 10, 2)));
  auto b = make(fast_options(server.base_url()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(*b.scorer->score("bed", {"pillow"})[0].score, 0.9);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(b.stats().llm_requests, 20);
  EXPECT_EQ(b.stats().prompt_tokens, 200);
  EXPECT_EQ(b.stats().completion_tokens, 40);
}

}  // namespace
}  // namespace ssr::reasoning
