// The subtractive rule on easy values: no light is black (every ink full), all of it white (no
// ink), one channel dark alone shows its ink's own colour, and the inks' shares in between.
#include "algorithms/subtractive.hpp"

#include <gtest/gtest.h>

namespace cg {

TEST(Subtractive, NoLightIsBlackAndAllOfItIsWhite)
{
    EXPECT_EQ(subtractiveColour(0, 0, 0, 2), 0x000000u);
    EXPECT_EQ(subtractiveColour(2, 2, 2, 2), 0xffffffu);
}

// A channel that sends nothing back is printed with all of its ink; the other two, sending back
// everything, with none: cyan ink alone leaves green and blue, magenta red and blue, yellow red
// and green.
TEST(Subtractive, OneDarkChannelShowsItsInk)
{
    EXPECT_EQ(subtractiveColour(0, 1, 1, 1), 0x00ffffu); // cyan
    EXPECT_EQ(subtractiveColour(1, 0, 1, 1), 0xff00ffu); // magenta
    EXPECT_EQ(subtractiveColour(1, 1, 0, 1), 0xffff00u); // yellow
    // Cyan and yellow inks together leave green alone.
    EXPECT_EQ(subtractiveColour(0, 1, 0, 1), 0x00ff00u);
}

// Ic = 1 of white 4 needs 3/4 of the cyan ink, leaving 1/4 of the red: 63.75 → 64 = 0x40. Im = 3
// of 4 leaves 191.25 → 191 = 0xbf of the green; Iy = 2 of 4 leaves 127.5 → 128 = 0x80 of the blue.
TEST(Subtractive, TheInksShareInBetween)
{
    EXPECT_DOUBLE_EQ(inkOf(1, 4), 0.75);
    EXPECT_DOUBLE_EQ(inkOf(3, 4), 0.25);
    EXPECT_EQ(subtractiveColour(1, 3, 2, 4), 0x40bf80u);
}

// More light than white needs no ink, and a negative I all of it: the ink stays within 0 … 1.
TEST(Subtractive, InkStaysWithinNoneAndAll)
{
    EXPECT_DOUBLE_EQ(inkOf(5, 4), 0.0);
    EXPECT_DOUBLE_EQ(inkOf(-1, 4), 1.0);
    EXPECT_EQ(subtractiveColour(5, -1, 4, 4), 0xff00ffu);
}

} // namespace cg
