adultsim_test(matches_test
  SOURCES runner_test.cpp
  LIBS matches)
target_compile_definitions(matches_test PRIVATE MATCH_BINARY="$<TARGET_FILE:match>")
add_dependencies(matches_test match)

adultsim_test(matches_oracle_perception_test
  SOURCES oracle_perception_test.cpp
  LIBS matches)

adultsim_test(matches_soccer_match_test
  SOURCES soccer_match_test.cpp
  LIBS matches)

adultsim_test(matches_worker_pool_test
  SOURCES worker_pool_test.cpp
  LIBS matches)

# vision perception: rendered cameras and networks on worker threads (a few seconds of 2v2)
adultsim_test(matches_vision_match_test
  SOURCES vision_match_test.cpp
  LIBS matches)

adultsim_test(matches_getup_trials_test
  SOURCES getup_trials_test.cpp
  LIBS matches)

adultsim_test(matches_robot_stats_test
  SOURCES robot_stats_test.cpp
  LIBS matches)

adultsim_test(matches_motion_script_test
  SOURCES motion_script_test.cpp
  LIBS matches)
