#pragma once
// The run's web page: index.html (a fixed page, app/output/page/index.html, embedded at build time)
// and the data files it reads with <script src>, which works from file:// where fetch() does not.
// Each data file calls a function of the page's OREHOLD object:
//   run.js                   OREHOLD.run({summary, series, walls})       (app/run/run_outputs.cpp)
//   frames/index.js          OREHOLD.frameIndex(count)
//   frames/frame_NNNNN.js    OREHOLD.frame(N, {t, x, y, r, a, fields, poly, walls, chains, wallChains})
#include <string>

#include "world.h"

namespace oh {

/// index.html, the same for every run.
const std::string& runPageHtml();

/// The state the page plays back, as frames/frame_NNNNN.js: positions, radii and angles, the
/// colour fields (speed m/s, contacts, load N/m, radius m, locked), polygon vertices, every wall
/// (ends, active flag), and the touching contacts with their normal force N/m (pairs: i, j, f_n;
/// wall contacts: i, wall, x, y, f_n). 6 significant digits (1 um at 1 m).
std::string pageFrameJs(const World& w, int index);

/// frames/index.js: how many frames there are (numbered 0 to count - 1).
std::string pageFrameIndexJs(int count);

/// The file name of frame `index` relative to the run folder.
std::string pageFramePath(int index);

} // namespace oh
