#pragma once
/// A 5x7 bitmap font for the frame overlay (digits, letters shown in capitals, and the
/// punctuation navbed prints), so that rendering needs no font file and no font library.

#include <array>
#include <cstdint>

namespace navbed::render {

/// Rows top to bottom, bit 4 the leftmost column. An unknown character draws a hollow box.
const std::array<std::uint8_t, 7>& Glyph(char c);

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

}  // namespace navbed::render
