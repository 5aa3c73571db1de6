// Which probe faces a frame captures: first captures, changes, the budget
// and how long a face may wait.

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "reflect/scene/probe_schedule.h"

using engine::FaceKeys;
using engine::ProbeFace;
using engine::ProbeSchedule;
using engine::ProbeUpdate;

namespace {

std::vector<FaceKeys> unchanging(uint32_t probes) { return std::vector<FaceKeys>(probes, FaceKeys{1, 2, 3, 4, 5, 6}); }

}  // namespace

TEST(ProbeSchedule, EveryFaceIsCapturedFirstAndAnUnchangedSceneNeverAgain) {
    ProbeSchedule schedule(2);
    const std::vector<FaceKeys> keys = unchanging(2);
    // The first frame takes every face, whatever the budget.
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 1).size(), 12u);
    for (int frame = 0; frame < 10; ++frame) EXPECT_TRUE(schedule.next(keys, ProbeUpdate::OnChange, 1).empty());
    EXPECT_EQ(schedule.capturedFaces(), 12u);
}

TEST(ProbeSchedule, OnlyTheFacesWhoseContentChangedAreCapturedAgain) {
    ProbeSchedule schedule(2);
    std::vector<FaceKeys> keys = unchanging(2);
    schedule.next(keys, ProbeUpdate::OnChange, 0);
    keys[0][1] = 99;
    keys[1][4] = 98;
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 0), (std::vector<ProbeFace>{{0, 1}, {1, 4}}));
    EXPECT_TRUE(schedule.next(keys, ProbeUpdate::OnChange, 0).empty());
    // A face back to its old content is out of date again: its capture shows the newer one.
    keys[0][1] = 2;
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 0), (std::vector<ProbeFace>{{0, 1}}));
}

// What a budget has to keep up with: the faces out of date when the frame
// was scheduled, those it took included, under any policy.
TEST(ProbeSchedule, CountsTheFacesOutOfDateWhetherTakenOrNot) {
    ProbeSchedule schedule(2);
    std::vector<FaceKeys> keys = unchanging(2);
    schedule.next(keys, ProbeUpdate::OnChange, 1);
    EXPECT_EQ(schedule.outOfDateFaces(), 12u);  // never captured
    schedule.next(keys, ProbeUpdate::Always, 1);
    EXPECT_EQ(schedule.outOfDateFaces(), 0u);  // due under Always, but current
    keys[0][1] = keys[0][2] = keys[1][5] = 99;
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 1).size(), 1u);
    EXPECT_EQ(schedule.outOfDateFaces(), 3u);
    schedule.next(keys, ProbeUpdate::Once, 1);
    EXPECT_EQ(schedule.outOfDateFaces(), 2u);
}

TEST(ProbeSchedule, CoarseCapturesStandUntilAFrameAsksForAFinerLevel) {
    ProbeSchedule schedule(2);
    std::vector<FaceKeys> keys = unchanging(2);
    schedule.next(keys, ProbeUpdate::OnChange, 0);
    // At level 2 a full-size capture is good enough, and the changed face is taken at level 2.
    keys[0][2] = 99;
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 0, 0, 2), (std::vector<ProbeFace>{{0, 2}}));
    EXPECT_EQ(schedule.coarsestLevel(0), 2u);
    EXPECT_EQ(schedule.coarsestLevel(1), 0u);
    EXPECT_TRUE(schedule.next(keys, ProbeUpdate::OnChange, 0, 0, 2).empty());
    // Level 1: the level-2 face is out of date, content unchanged or not; a coarser level takes nothing.
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 0, 0, 1), (std::vector<ProbeFace>{{0, 2}}));
    EXPECT_EQ(schedule.coarsestLevel(0), 1u);
    EXPECT_TRUE(schedule.next(keys, ProbeUpdate::OnChange, 0, 0, 3).empty());
    // Full size: out of date again, and under a budget like any other.
    keys[1][0] = 98;
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 1), (std::vector<ProbeFace>{{0, 2}}));
    EXPECT_EQ(schedule.outOfDateFaces(), 2u);
    EXPECT_EQ(schedule.coarsestLevel(0), 0u);
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 0), (std::vector<ProbeFace>{{1, 0}}));
}

TEST(ProbeSchedule, AlwaysTakesEveryFaceAndOnceNoneAfterTheFirst) {
    ProbeSchedule always(1), once(1);
    std::vector<FaceKeys> keys = unchanging(1);
    always.next(keys, ProbeUpdate::Always, 0);
    once.next(keys, ProbeUpdate::Once, 0);
    keys[0][0] = 77;
    EXPECT_EQ(always.next(keys, ProbeUpdate::Always, 0).size(), 6u);
    EXPECT_EQ(always.next(keys, ProbeUpdate::Always, 0).size(), 6u);
    EXPECT_TRUE(once.next(keys, ProbeUpdate::Once, 0).empty());
    EXPECT_EQ(once.framesOutOfDate({0, 0}), 1u);
}

TEST(ProbeSchedule, ABudgetTakesTheLongestWaitingFirst) {
    ProbeSchedule schedule(2);
    std::vector<FaceKeys> keys = unchanging(2);
    schedule.next(keys, ProbeUpdate::OnChange, 4);
    uint64_t version = 100;
    // Every face changes every frame: 12 out of date, 4 a frame, round robin.
    std::vector<std::vector<ProbeFace>> taken;
    for (int frame = 0; frame < 6; ++frame) {
        for (FaceKeys& probe : keys)
            for (uint64_t& key : probe) key = version++;
        taken.push_back(schedule.next(keys, ProbeUpdate::OnChange, 4));
        ASSERT_EQ(taken.back().size(), 4u);
    }
    EXPECT_EQ(taken[0], (std::vector<ProbeFace>{{0, 0}, {0, 1}, {0, 2}, {0, 3}}));
    EXPECT_EQ(taken[1], (std::vector<ProbeFace>{{0, 4}, {0, 5}, {1, 0}, {1, 1}}));
    EXPECT_EQ(taken[2], (std::vector<ProbeFace>{{1, 2}, {1, 3}, {1, 4}, {1, 5}}));
    EXPECT_EQ(taken[3], taken[0]);
}

TEST(ProbeSchedule, AlwaysUnderABudgetGoesRoundEveryFace) {
    // Changed or not, every face is due: oldest capture first.
    ProbeSchedule schedule(2);
    std::vector<FaceKeys> keys = unchanging(2);
    schedule.next(keys, ProbeUpdate::Always, 4);
    keys[1][5] = 42;
    for (int frame = 0; frame < 3; ++frame) schedule.next(keys, ProbeUpdate::Always, 4);
    for (uint32_t probe = 0; probe < 2; ++probe)
        for (uint32_t face = 0; face < 6; ++face) EXPECT_EQ(schedule.captures({probe, face}), 2u) << probe << "," << face;
    EXPECT_EQ(schedule.framesOutOfDate({1, 5}), 0u);
}

TEST(ProbeSchedule, NoFaceWaitsLongerThanItsBound) {
    // Random faces change each frame; with at most D out of date at once and
    // a budget of N, no face shows old content for more than ceil(D / N)
    // frames.
    std::mt19937 random(7);
    for (uint32_t budget : {1u, 2u, 3u, 5u}) {
        ProbeSchedule schedule(3);
        std::vector<FaceKeys> keys = unchanging(3);
        schedule.next(keys, ProbeUpdate::OnChange, budget);
        uint64_t version = 100, mostOutOfDate = 0, longestWait = 0;
        for (int frame = 0; frame < 500; ++frame) {
            for (FaceKeys& probe : keys)
                for (uint64_t& key : probe)
                    if (random() % 4 == 0) key = version++;
            schedule.next(keys, ProbeUpdate::OnChange, budget);
            uint64_t outOfDate = 0;
            for (uint32_t probe = 0; probe < 3; ++probe)
                for (uint32_t face = 0; face < 6; ++face) {
                    const uint64_t wait = schedule.framesOutOfDate({probe, face});
                    outOfDate += wait > 0 ? 1 : 0;
                    longestWait = std::max(longestWait, wait);
                }
            mostOutOfDate = std::max(mostOutOfDate, outOfDate + budget);
        }
        EXPECT_LE(longestWait, (mostOutOfDate + budget - 1) / budget) << "budget " << budget;
        EXPECT_GT(longestWait, 0u) << "budget " << budget << ": the test never made a face wait";
    }
}

TEST(ProbeSchedule, AProbeDrawnWholeTakesAllItsFacesWhenOneIsDue) {
    // Probe 1 is a paraboloid drawn directly: one changed face of it, under a
    // budget of one, brings the other five; probe 0's faces go one by one.
    ProbeSchedule schedule(2);
    std::vector<FaceKeys> keys = unchanging(2);
    schedule.next(keys, ProbeUpdate::OnChange, 1, 0b10);
    keys[0][2] = keys[0][3] = 97;
    keys[1][5] = 99;
    EXPECT_EQ(schedule.next(keys, ProbeUpdate::OnChange, 1, 0b10), (std::vector<ProbeFace>{{0, 2}}));
    const std::vector<ProbeFace> whole{{0, 3}, {1, 0}, {1, 1}, {1, 2}, {1, 3}, {1, 4}, {1, 5}};
    const std::vector<ProbeFace> second = schedule.next(keys, ProbeUpdate::OnChange, 1, 0b10);
    EXPECT_TRUE(second == std::vector<ProbeFace>({{0, 3}}) || second == std::vector<ProbeFace>(whole.begin() + 1, whole.end()))
        << "one due face a frame, the whole probe counting as one";
    const std::vector<ProbeFace> third = schedule.next(keys, ProbeUpdate::OnChange, 1, 0b10);
    std::vector<ProbeFace> both = second;
    both.insert(both.end(), third.begin(), third.end());
    std::sort(both.begin(), both.end(), [](const ProbeFace& a, const ProbeFace& b) {
        return a.probe != b.probe ? a.probe < b.probe : a.face < b.face;
    });
    EXPECT_EQ(both, whole);
    EXPECT_TRUE(schedule.next(keys, ProbeUpdate::OnChange, 1, 0b10).empty());
    EXPECT_EQ(schedule.captures({1, 0}), 2u) << "captured whole, with the face that changed";
}

TEST(ProbeSchedule, KeysForAnotherNumberOfProbesAreAnError) {
    ProbeSchedule schedule(2);
    EXPECT_THROW(schedule.next(unchanging(3), ProbeUpdate::OnChange, 0), std::exception);
}
