// Keys of an incremental relight's pieces of work (incremental/light_cache.h):
// what every piece shares (the build, the geometry and everything drawn from
// it, shaders, game files, options), and what one raw lightmap's direct
// light adds to that (the lights that may reach it, each with every
// parameter, and where they are in the light list).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "light_inputs.h"
#include "light_sources.h"

namespace q3 {

// The inputs every piece of a run depends on: the BSP but for what the light
// stage writes (entity lump, lightmaps, grid, vertex colours and lightmap
// coordinates) and for its light entities; the .srf; the fingerprint of the
// game's files (each archive's and loose file's path, size and time); the
// light options as given (`options`: the stage's arguments, without those
// that only say where the cache is) and the game.
uint64_t inputsKey(const LightInputs& in, const std::vector<std::string>& options, const std::string& game);

// One light with every parameter.
void hashLight(class StableHash& h, const Light& l);
// Each light's hash (hashLight alone), once for all the keys that name it.
std::vector<uint64_t> lightHashes(const std::vector<Light>& lights);

// A raw lightmap's light in pass `pass` (0 direct, b the b-th bounce): the
// inputs, the pass, its number, and its candidate lights' parameters in
// order (not their numbers in the light list: lights added or removed
// elsewhere leave the piece's key alone); `treeKey` when it may take the
// light tree's cuts (which depend on every light the tree holds).
uint64_t rawLightKey(uint64_t inputs, uint32_t pass, uint32_t raw, const std::vector<uint64_t>& lightHashes,
                     const std::vector<uint32_t>& candidates, uint64_t treeKey);

// The key of the light tree's lights (all area lights that feed it), from
// every light and its hash.
uint64_t lightTreeKey(const std::vector<Light>& lights, const std::vector<uint64_t>& lightHashes);

// The arguments of a light stage run that bear on its result: all but
// -incremental and -cachedir with its folder.
std::vector<std::string> resultArguments(const std::vector<std::string>& stageArgs);

}  // namespace q3
