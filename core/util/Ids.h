#pragma once
/// \file Ids.h
/// The one "no such element" value of every 32-bit id in the engine and its files: a vertex, a triangle,
/// a grid cell beside a boundary edge, a part, a colour.

#include <cstdint>

namespace harley {

inline constexpr std::uint32_t kNoId = 0xFFFFFFFFu;

}  // namespace harley
