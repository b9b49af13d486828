// The Raven formats' records on disk (RBSP 1 and FBSP 1 share them) and
// their conversion to the in-memory shape: the IBSP record for slot 0 plus
// RavenData for slots 1..3. The light grid on disk shares one point among
// cells whose bytes are within a few steps; in memory each cell has its own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bsp/bsp_types.h"

namespace q3 {

// On-disk record sizes of the lumps whose record differs from IBSP's.
inline constexpr size_t kRavenDrawVertBytes = 80;
inline constexpr size_t kRavenSurfaceBytes = 148;
inline constexpr size_t kRavenBrushSideBytes = 12;
inline constexpr size_t kRavenGridPointBytes = 30;

// Two grid points are shared when their styles are equal and every other
// byte differs by at most this (a direction byte may wrap around).
inline constexpr int kRavenGridShareTolerance = 4;
// The grid index array holds 16-bit indices.
inline constexpr size_t kRavenMaxGridPoints = 0xFFFF;

// The lump's on-disk record size in a Raven file, or 0 when it is IBSP's.
size_t ravenRecordSize(int lump);

// Split and join of the wider records.
void readRavenDrawVerts(const uint8_t* data, size_t count, Bsp& bsp);
void readRavenSurfaces(const uint8_t* data, size_t count, Bsp& bsp);
void readRavenBrushSides(const uint8_t* data, size_t count, Bsp& bsp);
std::vector<uint8_t> ravenDrawVertBytes(const Bsp& bsp);
std::vector<uint8_t> ravenSurfaceBytes(const Bsp& bsp);
std::vector<uint8_t> ravenBrushSideBytes(const Bsp& bsp);

// Expands the shared points through the index array into one point per cell
// (an index past the points gives a dark point and counts in `badIndices`),
// and fills lightGrid with slot 0.
void readRavenGrid(const std::vector<uint8_t>& points, const std::vector<uint8_t>& indices, Bsp& bsp,
                   size_t& badIndices);
// Shares the cells' points as q3map2 does: the first stored point within
// the tolerance serves a cell, else the cell's point is stored (up to
// kRavenMaxGridPoints; later cells that match none index one past the end,
// as q3map2's files do).
void shareRavenGrid(const std::vector<RavenGridPoint>& cells, std::vector<uint8_t>& points,
                    std::vector<uint8_t>& indices);

// The RBSP record defaults for a surface, vertex and grid point that have
// only static light: styles {0, 255, 255, 255}, lightmap numbers -3.
RavenSurface staticRavenSurface();
RavenGridPoint staticRavenGridPoint(const BspGridPoint& slot0);

// Gives a BSP read as IBSP (or built by the BSP stage) the Raven records'
// extra slots, unused, so it can be written as `format`.
void addStaticRavenData(Bsp& bsp);

}  // namespace q3
