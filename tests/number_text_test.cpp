// How the engine writes numbers into formulas and decisions, checked against strings typed by hand.
#include "core/text.hpp"

#include <gtest/gtest.h>

namespace cg {

TEST(NumberText, FormatNumberTrimsZerosAndUsesTheMinusSign)
{
    EXPECT_EQ(formatNumber(2.5), "2.5");
    EXPECT_EQ(formatNumber(-3), "\u22123");
    EXPECT_EQ(formatNumber(0.00625), "0.00625");
    EXPECT_EQ(formatNumber(6.123e-17), "0"); // cos 90° as computed
}

TEST(NumberText, ScientificNumberWritesAPowerOfTen)
{
    EXPECT_EQ(scientificNumber(5.551115123125783e-17), "5.6\u00d710\u207b\u00b9\u2077");
    EXPECT_EQ(scientificNumber(1.1e-16), "1.1\u00d710\u207b\u00b9\u2076");
    EXPECT_EQ(scientificNumber(2e-3), "2\u00d710\u207b\u00b3");
    EXPECT_EQ(scientificNumber(3.2e12), "3.2\u00d710\u00b9\u00b2");
    EXPECT_EQ(scientificNumber(9.96e-5), "1\u00d710\u207b\u2074"); // not 10×10⁻⁵
    EXPECT_EQ(scientificNumber(0), "0");
}

} // namespace cg
