# localization_replay: replays localization logs (telemetry.localization_logs) through the
# robot's FieldLocalization, with the logged parameters or changed ones.
add_executable(localization_replay localization_replay.cpp)
target_link_libraries(localization_replay PRIVATE agent_soccer CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
