#include "models/digiimage_card.hpp"

#include <cstdio>

namespace cg {

DigiImageCard::DigiImageCard() : memory_(static_cast<std::size_t>(side) * side)
{
    // A linear congruential sequence: the same "old contents" on every run.
    std::uint32_t x = 12345;
    for (auto& cell : memory_) {
        x = x * 1103515245u + 12345u;
        cell = static_cast<std::uint8_t>(x >> 24);
    }
}

bool DigiImageCard::out(int port, std::uint8_t value)
{
    if (port != controlPort) return false;
    if (value == selectCommand) {
        selected_ = true;
        showing_ = false;
    } else if (value == showCommand) {
        showing_ = true;
    } else {
        return false;
    }
    last_ = value;
    return true;
}

void DigiImageCard::poke(std::uint32_t offset, std::uint8_t value)
{
    if (offset < memory_.size()) memory_[offset] = value;
}

void DigiImageCard::fill(std::uint8_t value)
{
    for (std::uint32_t k = 0; k < memory_.size(); ++k) poke(k, value);
}

std::string segmentOffset(std::uint32_t segment, std::uint32_t offset)
{
    char b[16];
    std::snprintf(b, sizeof b, "%04X:%04X", segment & 0xffffu, offset & 0xffffu);
    return b;
}

std::string hexByte(int value)
{
    char b[8];
    std::snprintf(b, sizeof b, value > 0xff ? "%03XH" : "%02XH", value);
    return b;
}

} // namespace cg
