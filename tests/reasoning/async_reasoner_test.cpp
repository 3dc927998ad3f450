// SPDX-License-Identifier: Apache-2.0
// The openai backend in async mode against a local server: relevance_now() never waits (the kb's
// score, marked pending, while the request is in flight; one request per label however often it
// is asked), the answer is used once it is cached; a dead or garbage-answering server still ends
// in the kb's fallback; shutdown with a request in flight cancels it; one request, chunks and
// re-asks included, ends by its deadline. The server is held by a gate instead of timed delays.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "reasoning/llm_test_server.hpp"
#include "ssr/reasoning/caching_reasoner.hpp"
#include "ssr/reasoning/openai_backend.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::reasoning {
namespace {

using nlohmann::json;
using testing::CannedResponse;
using testing::completion;
using testing::LocalLlmServer;

ReasoningOptions async_options(const std::string& url) {
  // A total timeout far longer than any test waits: only a cancel or an answer ends a request.
  ReasoningOptions o = testing::local_llm_options(url, 0.5, 30, 0);
  o.llm_mode = "async";
  return o;
}

// Holds every request until open() (or the test's end); a server "slower than any cycle".
struct Gate {
  std::atomic<bool> open{false};
  void wait() const {
    while (!open) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
};

// Asks until the answer is no longer pending; the bound only keeps a broken build from hanging.
Relevance until_answered(Reasoner& r, const std::string& target, const std::string& label) {
  for (int i = 0; i < 20000; ++i) {
    const auto now = r.relevance_now(target, {label});
    if (!now[0].pending) return now[0];
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ADD_FAILURE() << label << " stayed pending";
  return {};
}

std::shared_ptr<CachingReasoner> caching(const std::shared_ptr<Reasoner>& r) {
  auto c = std::dynamic_pointer_cast<CachingReasoner>(r);
  EXPECT_TRUE(c);
  return c;
}

TEST(AsyncReasoner, PendingWithTheKbScoreWhileTheServerIsSlowThenTheCachedLlmAnswer) {
  Gate gate;
  LocalLlmServer server([&](const json&, int) {
    gate.wait();
    return CannedResponse{200, completion(R"({"scores":[{"label":"pillow","score":0.95,"reason":"on the bed"}]})"), 0};
  });
  const double kb_score = *make_reasoner({})->relevance("bed", {"pillow"})[0].score;
  auto r = make_reasoner(async_options(server.base_url()));
  ASSERT_TRUE(caching(r)->answers_asynchronously());
  const double waited_before = llm_wait_ms_on_this_thread();
  for (int cycle = 0; cycle < 5; ++cycle) {  // five planning cycles while the server holds the request
    const auto now = r->relevance_now("bed", {"pillow", "wall"});
    ASSERT_EQ(now.size(), 2u);
    EXPECT_TRUE(now[0].pending) << cycle;
    EXPECT_DOUBLE_EQ(*now[0].score, kb_score);
    EXPECT_FALSE(now[1].pending);  // meaningless labels are never sent, so never pending
    EXPECT_FALSE(now[1].score.has_value());
  }
  EXPECT_EQ(caching(r)->requests_in_flight(), 1u);
  EXPECT_EQ(r->stats().async_requests, 1);  // one request for five cycles of asking
  EXPECT_EQ(r->stats().pending_answers, 5);
  EXPECT_EQ(llm_wait_ms_on_this_thread(), waited_before);  // this thread never waited on the server
  gate.open = true;
  const Relevance answered = until_answered(*r, "bed", "pillow");
  EXPECT_DOUBLE_EQ(*answered.score, 0.95);
  EXPECT_EQ(answered.reason.rfind("llm: ", 0), 0u) << answered.reason;
  EXPECT_EQ(server.requests().size(), 1u);
  // relevance() (what `ssrzson relevance` calls) finds it in the cache too.
  EXPECT_DOUBLE_EQ(*r->relevance("bed", {"pillow"})[0].score, 0.95);
}

TEST(AsyncReasoner, SyncModeWaitsForTheAnswerInTheCycle) {
  LocalLlmServer server([](const json&, int) {
    return CannedResponse{200, completion(R"({"scores":[{"label":"pillow","score":0.95,"reason":"on the bed"}]})"), 0};
  });
  ReasoningOptions o = async_options(server.base_url());
  o.llm_mode = "sync";
  auto r = make_reasoner(o);
  EXPECT_FALSE(caching(r)->answers_asynchronously());
  const double waited = llm_wait_ms_on_this_thread();
  const auto now = r->relevance_now("bed", {"pillow"});
  EXPECT_FALSE(now[0].pending);
  EXPECT_DOUBLE_EQ(*now[0].score, 0.95);
  EXPECT_GT(llm_wait_ms_on_this_thread(), waited);  // the wait is counted on the caller's thread
  EXPECT_EQ(r->stats().async_requests, 0);
}

TEST(AsyncReasoner, KbBackendNeverAnswersPending) {
  auto r = make_reasoner({});
  EXPECT_FALSE(caching(r)->answers_asynchronously());  // llm_mode async is the default
  const auto now = r->relevance_now("bed", {"pillow", "sink"});
  EXPECT_FALSE(now[0].pending);
  EXPECT_FALSE(now[1].pending);
  EXPECT_EQ(caching(r)->requests_in_flight(), 0u);
}

TEST(AsyncReasoner, DeadServerEndsInTheKbFallback) {
  auto r = make_reasoner(async_options("http://127.0.0.1:" + std::to_string(testing::closed_port()) + "/v1"));
  const double kb_score = *make_reasoner({})->relevance("bed", {"sink"})[0].score;
  const auto first = r->relevance_now("bed", {"sink"});
  EXPECT_DOUBLE_EQ(*first[0].score, kb_score);
  const Relevance settled = until_answered(*r, "bed", "sink");
  EXPECT_DOUBLE_EQ(*settled.score, kb_score);
  EXPECT_EQ(settled.reason.rfind(std::string(kFallbackReasonPrefix), 0), 0u) << settled.reason;
  EXPECT_EQ(r->stats().fallbacks, 1);
}

TEST(AsyncReasoner, GarbageAnswersEndInTheKbFallback) {
  LocalLlmServer server([](const json&, int) { return CannedResponse{200, completion("I think 0.7-ish?"), 0}; });
  auto r = make_reasoner(async_options(server.base_url()));
  const double kb_score = *make_reasoner({})->relevance("bed", {"sink"})[0].score;
  const Relevance settled = until_answered(*r, "bed", "sink");
  EXPECT_DOUBLE_EQ(*settled.score, kb_score);
  EXPECT_EQ(settled.reason.rfind(std::string(kFallbackReasonPrefix), 0), 0u) << settled.reason;
  EXPECT_EQ(server.requests().size(), 2u);  // the invalid answer was asked once more, then the fallback
  EXPECT_GE(r->stats().llm_failures, 2);
}

TEST(AsyncReasoner, ShutdownWithARequestInFlightCancelsItInsteadOfWaitingForTheDeadline) {
  Gate gate;  // never opened before the reasoner is gone
  LocalLlmServer server([&](const json&, int) {
    gate.wait();
    return CannedResponse{200, completion(R"({"scores":[]})"), 0};
  });
  auto r = make_reasoner(async_options(server.base_url()));
  r->relevance_now("bed", {"pillow"});
  r->relevance_now("bed", {"sink"});  // queued behind the first: dropped on shutdown
  while (server.requests().empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const auto t0 = std::chrono::steady_clock::now();
  r.reset();  // cancels, joins the worker; the request's own deadline is 30 s away
  const double shutdown_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Not a performance threshold: without the cancel this would take the whole 30 s deadline.
  EXPECT_LT(shutdown_s, 15.0);
  EXPECT_EQ(server.requests().size(), 1u);  // the queued request was never sent
  gate.open = true;
}

TEST(AsyncReasoner, OneRequestEndsByItsDeadlineAcrossChunksAndReAsks) {
  // Every answer is garbage and takes 0.3 s; five one-label chunks with one re-ask each would send
  // ten requests (3 s) without a shared deadline. With total_timeout_s = 0.8 at most three start.
  LocalLlmServer server([](const json&, int) { return CannedResponse{200, completion("no json"), 0.3}; });
  ReasoningOptions o = async_options(server.base_url());
  o.total_timeout_s = 0.8;
  o.max_labels_per_request = 1;
  o.llm_mode = "sync";
  auto r = make_reasoner(o);
  const auto rows = r->relevance("bed", {"pillow", "sink", "nightstand", "lamp", "rug"});
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& row : rows) EXPECT_TRUE(row.score.has_value()) << row.label;  // all answered, by the kb
  EXPECT_LE(server.requests().size(), 3u);
  EXPECT_EQ(r->stats().fallbacks, 5);
}

TEST(AsyncReasoner, CommandLineDefaultBoundsAWholeRequestToTenSeconds) {
  EXPECT_DOUBLE_EQ(ReasoningOptions{}.total_timeout_s, 10.0);
  EXPECT_EQ(ReasoningOptions{}.llm_mode, "async");
  ReasoningOptions bad;
  bad.llm_mode = "later";
  EXPECT_THROW(make_reasoner(bad), Error);
}

}  // namespace
}  // namespace ssr::reasoning
