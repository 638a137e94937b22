// The DigiImage card of the sphere experiment (§3.2 routine 9, fig 3.16), emulated: 256 × 256
// cells of 256 grey levels, its frame memory at segment D000H (`Image_Screen[row, column]`,
// row by row), and its control port 300H. Routine 9 sends 01H to the port to take hold of the
// card, clears the memory with 00H, copies TonePtr into it and sends 08H to show it. The card's
// manual is not in the thesis: what 01H and 08H do here is what routine 9 says of them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cg {

class DigiImageCard {
public:
    static constexpr int side = 256;
    static constexpr int controlPort = 0x300;
    static constexpr std::uint32_t frameSegment = 0xD000;
    static constexpr std::uint8_t selectCommand = 0x01, showCommand = 0x08;

    // What the memory holds before anyone writes: left from before, a fixed pattern of noise.
    DigiImageCard();

    // OUT port, value. Anything but the control port, or a value the card does not know, is
    // ignored and said so by the returned false.
    bool out(int port, std::uint8_t value);
    // A byte written at D000:offset (offset = row · 256 + column).
    void poke(std::uint32_t offset, std::uint8_t value);
    // Image_Screen[row, column] := value, for every cell.
    void fill(std::uint8_t value);

    bool selected() const { return selected_; } // 01H was sent: the memory is the program's
    bool showing() const { return showing_; }   // 08H was sent: the monitor shows the memory
    std::uint8_t lastCommand() const { return last_; }
    const std::vector<std::uint8_t>& memory() const { return memory_; }

private:
    std::vector<std::uint8_t> memory_;
    bool selected_ = false, showing_ = false;
    std::uint8_t last_ = 0;
};

// "D000:0000", "300H": the addresses as the thesis writes them.
std::string segmentOffset(std::uint32_t segment, std::uint32_t offset);
std::string hexByte(int value);

} // namespace cg
