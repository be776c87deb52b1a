# agent_soccer: the soccer side of the robot software (localization, world model, behaviour and
# the agent that composes them per tick). Like the rest of agent/ it sees only robots/ and the
# GameController protocol codec.
if(NOT TARGET referee_protocol)
  message(STATUS "agent_soccer: not built, it needs referee_protocol (referee/ is skipped)")
  return()
endif()
add_library(agent_soccer
  ../behaviour/baseline_behaviour.cpp
  ../behaviour/behaviour.cpp
  ../behaviour/force_field_behaviour.cpp
  ../localization/field_distance_grid.cpp
  ../localization/field_localization.cpp
  ../localization/localization_log.cpp
  ../world_model/ball_filter.cpp
  ../world_model/game_state_tracker.cpp
  ../world_model/obstacle_tracker.cpp
  ../world_model/team_message_codec.cpp
  ../world_model/team_receiver.cpp
  head_control.cpp
  soccer_agent.cpp
)
target_include_directories(agent_soccer PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(agent_soccer PUBLIC robots referee_protocol Eigen3::Eigen)
