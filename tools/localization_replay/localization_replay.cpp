// Replays localization logs (written by a match with telemetry.localization_logs=true) through
// the robot's FieldLocalization and prints how the estimate did against the logged truth:
//   build/bin/localization_replay OUT/localization_*.log [--set key=value ...] [--threads N] [--json FILE]
//                                 [--stream-suffix S] [--trace DIR]
// --set changes the logged localization parameters (keys as under soccer.localization, e.g.
// circle_weight=3). With the logged parameters the figures are those of the game itself.
#include "agent/localization/localization_log.h"
#include "robots/config/config.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <future>
#include <iostream>
#include <vector>

namespace {

struct Figures {
  std::string file;
  agent::ReplayResult result;
};

agent::FieldLocalizationParams with_overrides(const agent::FieldLocalizationParams& logged, const std::string& file,
                                              const std::vector<std::string>& sets) {
  config::Layers layers;
  layers.merge(config::to_yaml(logged), file + " (logged parameters)");
  for (const auto& s : sets) layers.set(s);
  return config::read<agent::FieldLocalizationParams>(layers, "");
}

// One log's replay, with its trace when `trace_dir` is set.
agent::ReplayResult replay_one(const agent::LocalizationLog& log, const agent::FieldLocalizationParams& params,
                               const std::string& file, const std::string& trace_dir) {
  if (trace_dir.empty()) return agent::replay(log, params);
  const std::filesystem::path trace_file =
      std::filesystem::path(trace_dir) / (std::filesystem::path(file).stem().string() + ".csv");
  std::ofstream trace(trace_file);
  if (!trace) throw agent::LocalizationLogError(trace_file.string() + ": cannot open for writing");
  trace << "t_s,kind,est_x_m,est_y_m,est_theta_rad,confidence,anchored,line_points,goalposts,marks,own_half,"
           "teammate_ball,teammate_ball_anchored,true_x_m,true_y_m,true_theta_rad\n";
  trace.precision(6);
  robots::TimeUs now_us = 0;
  const agent::ReplayResult r = agent::replay(log, params, [&](const agent::LocalizationLogEntry& e, const agent::RobotPose& p) {
    using Kind = agent::LocalizationLogEntry::Kind;
    if (e.kind == Kind::predict) {
      now_us = e.now_us;
      return;
    }
    // resets get a row of their own, with the estimate they left
    const char* kind = e.kind == Kind::update             ? "frame"
                       : e.kind == Kind::truth            ? "truth"
                       : e.kind == Kind::initial_placement ? "placement"
                       : e.kind == Kind::penalty_reentry  ? "reentry"
                                                          : "fall";
    trace << robots::to_seconds(e.kind == Kind::truth ? e.now_us : now_us) << "," << kind << "," << p.X_FieldRobot.x()
          << "," << p.X_FieldRobot.y() << "," << p.X_FieldRobot.rotation_rad << "," << p.confidence << ","
          << p.symmetry_anchored << "," << e.percepts.line_points_m.size() << "," << e.percepts.goalposts.size() << ","
          << e.percepts.penalty_marks.size();
    if (e.kind == Kind::update)
      trace << "," << e.context.own_half << "," << e.context.teammate_ball_m.has_value() << ","
            << e.context.teammate_ball_anchored;
    else
      trace << ",,,";
    if (e.kind == Kind::truth) trace << "," << e.pose.x() << "," << e.pose.y() << "," << e.pose.rotation_rad << "\n";
    else trace << ",,,\n";
  });
  if (!trace) throw agent::LocalizationLogError(trace_file.string() + ": write failed");
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"localization_replay: a game's localization inputs through FieldLocalization again"};
  std::vector<std::string> files;
  std::vector<std::string> sets;
  int threads = 1;
  std::string json_file;
  app.add_option("logs", files, "localization logs (localization_<robot>.log)")->required();
  app.add_option("--set", sets, "key=value: a localization parameter (as under soccer.localization)");
  app.add_option("--threads", threads, "logs replayed at once")->check(CLI::PositiveNumber);
  app.add_option("--json", json_file, "also write the figures as JSON");
  std::string trace_dir;
  app.add_option("--trace", trace_dir,
                 "writes <log>.csv there: the estimate after every camera frame and reset (with the frame's own-half and "
                 "teammate-ball context) and the truth at the samples");
  std::string stream_suffix;
  app.add_option("--stream-suffix", stream_suffix,
                 "appended to the logged random stream name: the same game with other noise draws (compare "
                 "parameters over several, one game's figures move with the draws)");
  CLI11_PARSE(app, argc, argv);

  std::vector<Figures> figures;
  try {
    // read and configure everything first: a bad file or key fails before any replay runs
    std::vector<agent::LocalizationLog> logs;
    std::vector<agent::FieldLocalizationParams> params;
    for (const auto& f : files) {
      logs.push_back(agent::read_localization_log(f));
      logs.back().header.random_stream += stream_suffix;
      params.push_back(with_overrides(logs.back().header.params, f, sets));
    }
    figures.resize(files.size());
    for (std::size_t begin = 0; begin < files.size(); begin += static_cast<std::size_t>(threads)) {
      std::vector<std::future<agent::ReplayResult>> running;
      const std::size_t end = std::min(files.size(), begin + static_cast<std::size_t>(threads));
      for (std::size_t i = begin; i < end; ++i)
        running.push_back(std::async(std::launch::async, [&, i] { return replay_one(logs[i], params[i], files[i], trace_dir); }));
      for (std::size_t i = begin; i < end; ++i) figures[i] = {files[i], running[i - begin].get()};
    }
  } catch (const agent::LocalizationLogError& e) {
    std::fprintf(stderr, "localization_replay: %s\n", e.what());
    return 2;
  } catch (const config::Error& e) {
    std::fprintf(stderr, "localization_replay: %s\n", e.what());
    return 2;
  }

  nlohmann::json out = nlohmann::json::array();
  std::printf("%-40s %7s %9s %7s %7s %8s %6s\n", "log", "samples", "median_m", ">0.3m", ">1m", "mirrored", "jumps");
  for (const auto& f : figures) {
    const agent::ReplayResult& r = f.result;
    const double mirrored = r.errors_m.empty() ? 0.0 : static_cast<double>(r.mirrored) / static_cast<double>(r.errors_m.size());
    std::printf("%-40s %7zu %9.3f %7.3f %7.3f %8.3f %6d\n", std::filesystem::path(f.file).filename().c_str(),
                r.errors_m.size(), r.median_error_m(), r.share_above(0.3), r.share_above(1.0), mirrored, r.jumps);
    out.push_back({{"log", f.file},
                   {"samples", r.errors_m.size()},
                   {"localization_error_median_m", r.median_error_m()},
                   {"share_above_0_3_m", r.share_above(0.3)},
                   {"share_above_1_m", r.share_above(1.0)},
                   {"localization_mirrored_share", mirrored},
                   {"jumps", r.jumps}});
  }
  if (!json_file.empty()) {
    std::ofstream json(json_file);
    json << out.dump(2) << "\n";
    json.close();
    if (!json) {
      std::fprintf(stderr, "localization_replay: %s: cannot write\n", json_file.c_str());
      return 2;
    }
  }
  return 0;
}
