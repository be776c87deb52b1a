// Runs one match: builds the world from the match file, steps physics at its fixed step and
// the robots' control loops at their period, and writes result.json and config.yaml.
#pragma once

#include "matches/match_config.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace matches {

struct RunOptions {
  std::filesystem::path match_file;
  std::filesystem::path out_dir;
  std::filesystem::path robots_dir;
  bool progress = false;  ///< a progress line on stderr
  /// Threads for the robots' control ticks (which run beside the physics steps until their
  /// requests are due at the servos) and camera frames (physics runs on the calling thread, which
  /// counts); the result does not depend on it.
  int threads = 1;
  /// With a path: an MP4 video of the overview camera (MatchConfig::video).
  std::filesystem::path video_file;
};

/// Runs `match` to its duration. On success writes out_dir/result.json and returns it; on a
/// failure during the run writes out_dir/failure.json (why, and when) and rethrows.
nlohmann::json run_match(const MatchConfig& match, const RunOptions& options);

}  // namespace matches
