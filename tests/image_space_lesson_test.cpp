// L10 on its built-in scenes: what its steps claim holds. The z-buffer's frame matches the ray-cast
// reference to within 1 pixel in 1000 (only a centre exactly on a shared edge may go either way;
// today none does), fig 2.22's walls defeat every whole-line order, and the probe's winner is
// the pixel the frame shows.
#include "lessons/lessons.hpp"
#include "records.hpp"

#include <gtest/gtest.h>

namespace cg {

namespace {

const std::vector<std::pair<std::string, Params>>& views()
{
    static const std::vector<std::pair<std::string, Params>> all = {
        {"default", {}},
        {"from the left", {{"theta", 30}, {"phi", 80}}},
        {"from below", {{"theta", 135}, {"phi", 120}, {"D", 12}}},
        {"large frame", {{"size", 128}, {"S", 1}}},
    };
    return all;
}

} // namespace

TEST(ImageSpaceLesson, TheZBufferMatchesTheRayCastOnEveryModel)
{
    const LessonProgram* p = findLessonProgram("L10");
    ASSERT_NE(p, nullptr);
    const auto& models = p->param("model")->choices;
    for (std::size_t m = 0; m < models.size(); ++m)
        for (const auto& [name, given] : views()) {
            Params q = given;
            q["model"] = static_cast<double>(m);
            const auto steps = test::runLesson("L10", q);
            const Step* compare = test::findStep(steps, "compare");
            ASSERT_NE(compare, nullptr) << models[m] << ", " << name;
            const double differing = test::findRecord<ScalarRecord>(*compare, "differing")->value;
            const double pixels = test::findRecord<ScalarRecord>(*compare, "pixel_count")->value;
            EXPECT_LE(differing, pixels / 1000) << models[m] << ", " << name;
        }
}

TEST(ImageSpaceLesson, NoWholeLineOrderDrawsFigure222Right)
{
    const auto steps = test::runLesson("L10");
    for (const char* id : {"sorted_nearest", "sorted_farthest", "sorted_middle"}) {
        const Step* s = test::findStep(steps, id);
        ASSERT_NE(s, nullptr) << id;
        EXPECT_GT(test::findRecord<ScalarRecord>(*s, "wrong_columns")->value, 0) << id;
    }
    const Step* overlap = test::findStep(steps, "overlap_scene");
    EXPECT_EQ(test::findRecord<DecisionRecord>(*overlap, "ranges_overlap")->outcome, "overlap");
}

TEST(ImageSpaceLesson, ThePixelShowsItsNearestCandidate)
{
    const auto steps = test::runLesson("L10");
    const Step* probe = test::findStep(steps, "probe");
    ASSERT_NE(probe, nullptr);
    int inFront = 0, candidates = 0;
    for (const Record& r : probe->records)
        if (const auto* d = std::get_if<DecisionRecord>(&r); d && d->test == "candidate") {
            ++candidates;
            inFront += d->outcome == "in_front";
        }
    EXPECT_EQ(candidates, 2) << "the two squares overlap at the frame's centre";
    EXPECT_EQ(inFront, 1);
    EXPECT_EQ(test::findRecord<ScalarRecord>(*probe, "winner_face")->value, 1) << "the nearer square, face 1 counted from 0";
}

} // namespace cg
