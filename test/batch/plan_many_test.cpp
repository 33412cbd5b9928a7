#include "hvg/batch/plan_many.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "support/test_support.h"

namespace hvg {
namespace {

std::vector<PlanQuery> randomQueries(const Grid& g, size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<PlanQuery> queries;
  for (size_t i = 0; i < n; ++i)
    queries.push_back(
        {test::randomVertexTouchingFree(g, rng), test::randomVertexTouchingFree(g, rng)});
  return queries;
}

// The batch's answer for one query, computed the plain way: one search, one post-processor.
void expectSameAsAlone(const Grid& g, const PlanManyOptions& o, const std::vector<PlanQuery>& qs,
                       const std::vector<PlanResult>& got) {
  ASSERT_EQ(got.size(), qs.size());
  auto search = makeSearch(o.search, g, o.weight);
  auto post = makePostProcessor(o.post, o.postOptions);
  for (size_t i = 0; i < qs.size(); ++i) {
    const SearchResult s = search->search(qs[i].start, qs[i].goal);
    ASSERT_TRUE(got[i].ok) << i << ": " << got[i].error;
    ASSERT_EQ(got[i].search.found, s.found) << i;
    EXPECT_EQ(got[i].search.path, s.path) << i;
    EXPECT_EQ(got[i].search.expanded, s.expanded) << i;
    if (!s.found) continue;
    EXPECT_EQ(got[i].post.path, post->run(g, s.path).path) << i;
    EXPECT_EQ(got[i].post.path.front(), toPoint(qs[i].start)) << i;
    EXPECT_EQ(got[i].post.path.back(), toPoint(qs[i].goal)) << i;
  }
}

void expectIdentical(const std::vector<PlanResult>& a, const std::vector<PlanResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].ok, b[i].ok) << i;
    EXPECT_EQ(a[i].error, b[i].error) << i;
    EXPECT_EQ(a[i].search.found, b[i].search.found) << i;
    EXPECT_EQ(a[i].search.path, b[i].search.path) << i;
    EXPECT_EQ(a[i].search.length, b[i].search.length) << i;
    EXPECT_EQ(a[i].post.path, b[i].post.path) << i;
    EXPECT_EQ(a[i].post.length, b[i].post.length) << i;
    EXPECT_EQ(a[i].post.hvg.graphVertices, b[i].post.hvg.graphVertices) << i;
    EXPECT_EQ(a[i].check.valid(), b[i].check.valid()) << i;
  }
}

TEST(PlanMany, EveryWorkerCountGivesTheOneWorkerResultsInQueryOrder) {
  const Grid g = test::randomGrid(96, 80, 0.3, 4);
  const std::vector<PlanQuery> qs = randomQueries(g, 150, 9);
  for (const char* post : {"hvg", "hvgplus", "greedy"}) {
    PlanManyOptions o;
    o.post = post;
    o.search = "astar";
    o.checkPaths = true;
    o.jobs = 1;
    const std::vector<PlanResult> one = planMany(g, qs, o);
    expectSameAsAlone(g, o, qs, one);
    for (unsigned jobs : {2u, 3u, 8u}) {
      o.jobs = jobs;
      SCOPED_TRACE(std::string(post) + ", jobs " + std::to_string(jobs));
      expectIdentical(planMany(g, qs, o), one);
    }
  }
}

TEST(PlanMany, SharedMapScenarioIdenticalOnTwoWorkers) {
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  const std::string map = test::sharedMapsDir() + "/street/512/Berlin_0_512.map";
  const Grid g = readMovingAiMap(map);
  std::vector<PlanQuery> qs;
  for (const ScenarioQuery& q : readScenario(map + ".scen"))
    qs.push_back({{q.startX, q.startY}, {q.goalX, q.goalY}});
  qs.resize(400);
  PlanManyOptions o;
  o.checkPaths = true;
  o.jobs = 1;
  const std::vector<PlanResult> one = planMany(g, qs, o);
  o.jobs = 2;
  const std::vector<PlanResult> two = planMany(g, qs, o);
  expectIdentical(two, one);
  size_t found = 0;
  for (const PlanResult& r : two) {
    found += r.search.found;
    EXPECT_TRUE(r.check.valid()) << r.check.message;
    EXPECT_LE(r.post.length, r.search.length * (1 + 1e-12));
  }
  EXPECT_EQ(found, qs.size());
}

TEST(PlanMany, AFailingQueryIsReportedAndTheOthersRun) {
  const Grid g = gridFromRows({"....", ".@@.", ".@@.", "...."});
  std::vector<PlanQuery> qs = {{{0, 0}, {4, 4}},   // fine
                               {{2, 2}, {4, 4}},   // the start touches no free cell
                               {{0, 0}, {9, 0}},   // the goal is outside the map
                               {{4, 0}, {0, 4}}};  // fine
  for (unsigned jobs : {1u, 2u}) {
    PlanManyOptions o;
    o.jobs = jobs;
    const std::vector<PlanResult> r = planMany(g, qs, o);
    ASSERT_EQ(r.size(), 4u);
    EXPECT_TRUE(r[0].ok && r[0].search.found);
    EXPECT_FALSE(r[1].ok);
    EXPECT_NE(r[1].error.find('2'), std::string::npos) << r[1].error;
    EXPECT_FALSE(r[1].search.found);
    EXPECT_FALSE(r[2].ok);
    EXPECT_NE(r[2].error.find('9'), std::string::npos) << r[2].error;
    EXPECT_TRUE(r[3].ok && r[3].search.found);
    EXPECT_EQ(r[3].post.path.front(), (Point{4, 0}));
  }
}

TEST(PlanMany, NoPathIsAResultNotAnError) {
  const Grid g = gridFromRows({"..@..", "..@..", "..@.."});
  const std::vector<PlanResult> r = planMany(g, {{{0, 0}, {5, 0}}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].ok);
  EXPECT_FALSE(r[0].search.found);
  EXPECT_TRUE(r[0].post.path.empty());
}

TEST(PlanMany, BadOptionsThrowBeforePlanning) {
  const Grid g(8, 8);
  const std::vector<PlanQuery> qs = {{{0, 0}, {8, 8}}};
  PlanManyOptions o;
  o.search = "dijkstra";
  EXPECT_THROW(planMany(g, qs, o), Error);
  o = PlanManyOptions();
  o.post = "taut";
  EXPECT_THROW(planMany(g, qs, o), Error);
  o = PlanManyOptions();
  o.search = "wastar";
  o.weight = 0.5;
  EXPECT_THROW(planMany(g, qs, o), Error);
  o = PlanManyOptions();
  o.search = "theta";
  o.post = "stringpull";
  EXPECT_THROW(planMany(g, qs, o), Error);
  o.search = "astar";
  EXPECT_NO_THROW(planMany(g, qs, o));
  o.post = "hvgplus";
  o.postOptions.plus.tile = 0;
  EXPECT_THROW(planMany(g, qs, o), Error);
}

TEST(PlanMany, EmptyBatchAndKeepSearchPath) {
  const Grid g = test::randomGrid(30, 30, 0.2, 1);
  EXPECT_TRUE(planMany(g, {}).empty());
  const std::vector<PlanQuery> qs = randomQueries(g, 10, 2);
  PlanManyOptions o;
  o.keepSearchPath = false;
  const std::vector<PlanResult> without = planMany(g, qs, o);
  const std::vector<PlanResult> with = planMany(g, qs);
  for (size_t i = 0; i < qs.size(); ++i) {
    EXPECT_TRUE(without[i].search.path.empty());
    EXPECT_EQ(without[i].search.length, with[i].search.length);
    EXPECT_EQ(without[i].post.path, with[i].post.path);
    EXPECT_EQ(with[i].search.found, !with[i].search.path.empty());
  }
}

TEST(PlanMany, ProgressCountsEveryFinishedQueryInOrder) {
  const Grid g = test::randomGrid(40, 40, 0.25, 3);
  const std::vector<PlanQuery> qs = randomQueries(g, 60, 4);
  PlanManyOptions o;
  o.jobs = 3;
  std::vector<size_t> counts;  // the calls are serialised: no lock needed here
  o.progress = [&counts](size_t finished) { counts.push_back(finished); };
  planMany(g, qs, o);
  ASSERT_EQ(counts.size(), qs.size());
  for (size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(counts[i], i + 1);
}

TEST(PlanMany, AStopConditionLeavesTheRestStopped) {
  const Grid g = test::randomGrid(40, 40, 0.25, 5);
  const std::vector<PlanQuery> qs = randomQueries(g, 50, 6);
  std::atomic<bool> enough{false};
  PlanManyOptions o;
  o.jobs = 2;
  o.progress = [&enough](size_t finished) {
    if (finished == 10) enough = true;
  };
  o.stop = StopCondition([&enough] { return enough.load(); });
  const std::vector<PlanResult> r = planMany(g, qs, o);
  size_t ran = 0;
  size_t stopped = 0;
  for (const PlanResult& x : r) {
    ran += x.ok;
    stopped += !x.ok && x.error.find("stopped") != std::string::npos;
  }
  EXPECT_EQ(ran + stopped, qs.size());
  EXPECT_GE(ran, 10u);
  EXPECT_LE(ran, 11u);  // the other worker's query may finish before it looks
}

TEST(PlanMany, AStopDuringAQueryStopsItsSearch) {
  const Grid g = test::randomGrid(300, 300, 0.3, 12);
  std::mt19937_64 rng(1);
  Vertex s = test::randomVertexTouchingFree(g, rng);
  Vertex t = s;
  while (distance(s, t) < 300) t = test::randomVertexTouchingFree(g, rng);
  std::atomic<int> checks{0};
  PlanManyOptions o;
  o.search = "astar";
  o.jobs = 1;
  o.stop = StopCondition([&checks] { return checks++ > 0; });  // fires at the second check
  const std::vector<PlanResult> r = planMany(g, {{s, t}}, o);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].ok);
  EXPECT_TRUE(r[0].search.stopped);
  EXPECT_NE(r[0].error.find("stopped while"), std::string::npos) << r[0].error;
  EXPECT_GE(checks.load(), 2);
  o.stop = StopCondition();
  EXPECT_TRUE(planMany(g, {{s, t}}, o)[0].ok);
}

TEST(PlanMany, ACallbackThatThrowsStopsTheBatchAndReachesTheCaller) {
  const Grid g = test::randomGrid(40, 40, 0.25, 7);
  const std::vector<PlanQuery> qs = randomQueries(g, 40, 8);
  PlanManyOptions o;
  o.jobs = 2;
  o.progress = [](size_t finished) {
    if (finished == 5) throw std::runtime_error("enough");
  };
  EXPECT_THROW(planMany(g, qs, o), std::runtime_error);
}

TEST(PlanMany, JobsZeroMeansOnePerCore) {
  const Grid g = test::randomGrid(40, 40, 0.25, 9);
  const std::vector<PlanQuery> qs = randomQueries(g, 200, 10);
  const size_t cores = std::max(1u, std::thread::hardware_concurrency());
  std::mutex m;
  std::condition_variable all;
  std::set<std::thread::id> ids;
  PlanManyOptions o;  // jobs = 0
  // Each worker's first check waits until `cores` workers have checked in (or 30 s have passed):
  // so all of them take part, and a worker beyond them would find queries left and check in too.
  o.stop = StopCondition([&] {
    std::unique_lock<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
    all.notify_all();
    all.wait_for(lock, std::chrono::seconds(30), [&] { return ids.size() >= cores; });
    return false;
  });
  const std::vector<PlanResult> r = planMany(g, qs, o);
  EXPECT_EQ(ids.size(), cores);
  for (const PlanResult& x : r) EXPECT_TRUE(x.ok) << x.error;
}

}  // namespace
}  // namespace hvg
