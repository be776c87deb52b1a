# Unit tests of the robot software's motion and estimation modules.
foreach(test
    estimation/attitude_estimator
    estimation/balance_state_estimator
    motion/capture_step_planner
    motion/fall_detector
    motion/gait
    motion/in_walk_kick
    motion/joint_layout
    motion/keyframe_player
    motion/leg_kinematics
    motion/lip
    motion/servo_compensation)
  get_filename_component(name ${test} NAME)
  adultsim_test(agent_${name}_test SOURCES ${test}_test.cpp LIBS agent)
endforeach()

# The gait on the simulated robot: a few seconds of physics per case.
if(TARGET world)
  adultsim_test(agent_gait_walk_test SOURCES motion/gait_walk_test.cpp LIBS agent world)
  adultsim_test(agent_motion_control_test SOURCES motion/motion_control_test.cpp LIBS agent world)
endif()

# Unit tests of the soccer modules: localization, world model, behaviour, the composed agent.
if(TARGET agent_soccer)
  foreach(test
      behaviour/baseline_behaviour
      behaviour/behaviour
      behaviour/force_field_behaviour
      localization/field_distance_grid
      localization/field_localization
      localization/localization_log
      soccer/soccer_agent
      world_model/ball_filter
      world_model/game_state_tracker
      world_model/obstacle_tracker
      world_model/team_message_codec
      world_model/team_receiver)
    get_filename_component(name ${test} NAME)
    adultsim_test(agent_${name}_test SOURCES ${test}_test.cpp LIBS agent_soccer)
  endforeach()
endif()

# The robot's vision (its own library, agent_vision).
if(TARGET agent_vision)
  add_subdirectory(vision)
endif()

# build/bin/localization_replay, run as a user would
if(TARGET localization_replay)
  adultsim_test(agent_localization_replay_test SOURCES localization/localization_replay_test.cpp LIBS agent_soccer)
  target_compile_definitions(agent_localization_replay_test PRIVATE REPLAY_BINARY="$<TARGET_FILE:localization_replay>")
  add_dependencies(agent_localization_replay_test localization_replay)
endif()
