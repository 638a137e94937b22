// sinDeg and cosDeg: exact where a student checks by hand, std::sin elsewhere.
#include "core/angles.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace cg {

TEST(Angles, ExactAtTheAnglesOfTheTextbook)
{
    EXPECT_EQ(sinDeg(0), 0.0);
    EXPECT_EQ(sinDeg(30), 0.5);
    EXPECT_EQ(sinDeg(90), 1.0);
    EXPECT_EQ(sinDeg(150), 0.5);
    EXPECT_EQ(sinDeg(180), 0.0);
    EXPECT_EQ(sinDeg(210), -0.5);
    EXPECT_EQ(sinDeg(270), -1.0);
    EXPECT_EQ(sinDeg(-90), -1.0);
    EXPECT_EQ(sinDeg(-30), -0.5);
    EXPECT_EQ(sinDeg(720 + 30), 0.5);
    EXPECT_EQ(cosDeg(0), 1.0);
    EXPECT_EQ(cosDeg(60), 0.5);
    EXPECT_EQ(cosDeg(90), 0.0);
    EXPECT_EQ(cosDeg(120), -0.5);
    EXPECT_EQ(cosDeg(180), -1.0);
    EXPECT_EQ(cosDeg(-60), 0.5);
}

TEST(Angles, AgreeWithTheLibraryEverywhereElse)
{
    for (double d = -720; d <= 720; d += 7.25) {
        EXPECT_NEAR(sinDeg(d), std::sin(d * 3.14159265358979323846 / 180), 1e-13) << d;
        EXPECT_NEAR(cosDeg(d), std::cos(d * 3.14159265358979323846 / 180), 1e-13) << d;
    }
    // 60° is not exact in binary: it must be the library's value, not a table's.
    EXPECT_NEAR(sinDeg(60), std::sqrt(3.0) / 2, 1e-16);
}

} // namespace cg
