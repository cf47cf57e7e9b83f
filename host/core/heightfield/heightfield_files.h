// Height maps from files: PGM (Netpbm P2 ASCII and P5 binary, 8 or 16 bits per sample) and PNG
// (16-bit grey through stb_image's stbi_load_16; 8-bit and colour files are read too, as their
// first channel widened to 16 bits). Heights come out normalised to [0, 1] (sample / maxval), row 0
// the image's top row = z index 0; the scene's heightScale gives them their size.
//
// Every failure names the file and the place: "hill.pgm: line 3: expected the maxval (an integer
// 1..65535), got \"x\"", "hill.pgm: byte 20: the raster ends after 7 of 16 samples".
#pragma once

#include <filesystem>

#include "../error.h"
#include "heightfield_grid.h"

namespace curtain {

// Netpbm "PGM" (netpbm.sourceforge.net/doc/pgm.html): magic P2 or P5, width, height, maxval, each
// separated by whitespace with '#' comments to the end of a line; P5 then one whitespace byte and
// width * height samples of 1 byte (maxval < 256) or 2 bytes big-endian; P2 decimal samples.
Result<HeightSamples> parsePgm(const std::string& bytes, const std::string& file);
Result<HeightSamples> loadPgm(const std::filesystem::path& path);

Result<HeightSamples> loadPng16(const std::filesystem::path& path);

// By extension: .pgm, or .png; anything else is an error naming the extension.
Result<HeightSamples> loadHeightMap(const std::filesystem::path& path);

}  // namespace curtain
